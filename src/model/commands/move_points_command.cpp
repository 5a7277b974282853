#include "model/commands/move_points_command.h"

namespace curves::model {

MovePointsCommand::MovePointsCommand(Document& document, CurveId curve, Target target, std::vector<int> indices,
                                     std::vector<engine::Vec3> to, const QString& text)
    : QUndoCommand(text), m_document(document), m_curve(curve), m_target(target), m_indices(std::move(indices))
{
    const CurveData* data = document.curve(curve);
    const auto& source = target == Target::Points ? data->spec.points : data->spec.tangents;
    m_flat = data->spec.dimension == 2;
    for (int i : m_indices)
        m_from.push_back(source[static_cast<std::size_t>(i)]);
    setDestination(std::move(to));
}

void MovePointsCommand::setDestination(std::vector<engine::Vec3> to)
{
    m_to = std::move(to);
    for (engine::Vec3& p : m_to) {
        if (m_flat)
            p.z() = 0.0;
        p = canonical(p);
    }
    setObsolete(m_from == m_to);
}

void MovePointsCommand::apply(const std::vector<engine::Vec3>& values)
{
    if (m_target == Target::Points)
        m_document.setPoints(m_curve, m_indices, values);
    else
        m_document.setTangents(m_curve, m_indices, values);
}

void MovePointsCommand::redo()
{
    if (m_skipRedo) {
        m_skipRedo = false;
        return;
    }
    apply(m_to);
}

void MovePointsCommand::undo()
{
    apply(m_from);
}

}  // namespace curves::model
