#include "model/commands/move_points_command.h"

#include "model/commands/command_ids.h"

namespace curves::model {

MovePointsCommand::MovePointsCommand(Document& document, CurveId curve, Target target, std::vector<int> indices,
                                     std::vector<engine::Vec3> to, quint64 gesture, const QString& text)
    : QUndoCommand(text), m_document(document), m_curve(curve), m_target(target), m_indices(std::move(indices)),
      m_to(std::move(to)), m_gesture(gesture)
{
    const CurveData* data = document.curve(curve);
    const auto& source = target == Target::Points ? data->spec.points : data->spec.tangents;
    for (int i : m_indices)
        m_from.push_back(source[static_cast<std::size_t>(i)]);
    for (engine::Vec3& p : m_to)
        p = canonical(p);
    setObsolete(m_from == m_to);
}

void MovePointsCommand::redo()
{
    if (m_target == Target::Points)
        m_document.setPoints(m_curve, m_indices, m_to);
    else
        m_document.setTangents(m_curve, m_indices, m_to);
}

void MovePointsCommand::undo()
{
    if (m_target == Target::Points)
        m_document.setPoints(m_curve, m_indices, m_from);
    else
        m_document.setTangents(m_curve, m_indices, m_from);
}

int MovePointsCommand::id() const
{
    return m_target == Target::Points ? MovePointsId : MoveTangentsId;
}

bool MovePointsCommand::mergeWith(const QUndoCommand* other)
{
    const auto& o = static_cast<const MovePointsCommand&>(*other);
    if (m_gesture == 0 || o.m_gesture != m_gesture || o.m_curve != m_curve || o.m_indices != m_indices)
        return false;  // a new drag starts a new undo step
    m_to = o.m_to;
    setObsolete(m_to == m_from);  // dragged back home: the entry disappears
    return true;
}

}  // namespace curves::model
