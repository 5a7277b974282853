#include "model/commands/move_points_command.h"

#include <QCoreApplication>

namespace curves::model {

MovePointsCommand::MovePointsCommand(Document& document, CurveId curve, Target target, std::vector<int> indices,
                                     std::vector<engine::Vec3> to, const QString& text)
    : QUndoCommand(text), m_document(document), m_curve(curve), m_target(target), m_indices(std::move(indices)), m_text(text)
{
    const CurveData* data = document.curve(curve);
    const auto& source = target == Target::Points ? data->spec.points : data->spec.tangents;
    m_dimension = data->spec.dimension;
    m_mayLeavePlane = m_dimension == 2 && !engine::isGraphKind(data->spec.kind);
    for (int i : m_indices)
        m_from.push_back(source[static_cast<std::size_t>(i)]);
    setDestination(std::move(to));
}

void MovePointsCommand::setDestination(std::vector<engine::Vec3> to)
{
    m_to = std::move(to);
    m_raises = false;
    for (engine::Vec3& p : m_to) {
        if (m_dimension == 2 && !m_mayLeavePlane)
            p.z() = 0.0;
        p = canonical(p);
        m_raises = m_raises || (m_mayLeavePlane && p.z() != 0.0);
    }
    setText(m_raises ? QCoreApplication::translate("MovePointsCommand", "%1 (the curve becomes 3-D)").arg(m_text) : m_text);
    setObsolete(m_from == m_to);
}

void MovePointsCommand::apply(const std::vector<engine::Vec3>& values, int dimension)
{
    const CurveData* c = m_document.curve(m_curve);
    if (c && c->spec.dimension != dimension) {  // into space or back: the spec changes as a whole
        engine::CurveSpec spec = c->spec;
        spec.dimension = dimension;
        auto& target = m_target == Target::Points ? spec.points : spec.tangents;
        for (std::size_t k = 0; k < m_indices.size(); ++k)
            target[static_cast<std::size_t>(m_indices[k])] = values[k];
        m_document.setSpec(m_curve, std::move(spec));
        return;
    }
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
    apply(m_to, m_raises ? 3 : m_dimension);
}

void MovePointsCommand::undo()
{
    apply(m_from, m_dimension);
}

}  // namespace curves::model
