#include "model/commands/remove_points_command.h"

#include "engine/bezier_nodes.h"

#include <algorithm>

namespace curves::model {

RemovePointsCommand::RemovePointsCommand(Document& document, CurveId curve, std::vector<int> indices,
                                         const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), m_document(document), m_curve(curve)
{
    std::sort(indices.begin(), indices.end());
    indices.erase(std::unique(indices.begin(), indices.end()), indices.end());
    const engine::CurveSpec& spec = document.curve(curve)->spec;
    for (int i : indices) {
        if (m_runs.empty() || m_runs.back().index + int(m_runs.back().points.size()) != i)
            m_runs.push_back({i, {}, {}, {}, {}});
        m_runs.back().points.push_back(spec.points[static_cast<std::size_t>(i)]);
        if (std::size_t(i) < spec.tangents.size())
            m_runs.back().tangents.push_back(spec.tangents[static_cast<std::size_t>(i)]);
        if (std::size_t(i) < spec.tensions.size())
            m_runs.back().tensions.push_back(spec.tensions[static_cast<std::size_t>(i)]);
    }
    for (PointRun& run : m_runs)
        run.nodes = engine::nodesAmong(spec, run.index, int(run.points.size()));
    setObsolete(m_runs.empty());
}

void RemovePointsCommand::redo()
{
    m_document.removePoints(m_curve, m_runs);
}

void RemovePointsCommand::undo()
{
    m_document.insertPoints(m_curve, m_runs);
}

}  // namespace curves::model
