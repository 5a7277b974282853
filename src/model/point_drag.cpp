#include "model/point_drag.h"

#include "engine/bezier_nodes.h"

#include <algorithm>

namespace curves::model {

PointDrag::PointDrag(Document& document, std::unique_ptr<MovePointsCommand> command, std::vector<Follower> followers)
    : m_document(document), m_command(std::move(command)), m_followers(std::move(followers)),
      m_userCount(m_command->indices().size() - std::min(m_followers.size(), m_command->indices().size()))
{
    m_document.beginLiveEdit(m_command->curve());
}

PointDrag::~PointDrag()
{
    cancel();
}

CurveId PointDrag::curve() const noexcept
{
    return m_command->curve();
}

std::span<const int> PointDrag::indices() const noexcept
{
    return std::span<const int>(m_command->indices()).first(m_userCount);
}

std::span<const engine::Vec3> PointDrag::starts() const noexcept
{
    return std::span<const engine::Vec3>(m_command->from()).first(m_userCount);
}

void PointDrag::moveTo(std::vector<engine::Vec3> to)
{
    const CurveData* c = m_command ? m_document.curve(m_command->curve()) : nullptr;
    if (!c || to.size() != m_userCount)
        return;  // one position for each dragged point, or nothing moves
    const std::vector<engine::Vec3>& from = m_command->from();
    for (std::size_t k = 0; k < m_followers.size(); ++k) {
        const Follower& f = m_followers[k];
        const std::size_t lead = std::size_t(f.lead);
        const engine::Vec3& start = from[m_userCount + k];
        if (f.rule == Follower::Rule::Carried)  // keeps its offset from the anchor it belongs to
            to.push_back(start + (to[lead] - from[lead]));
        else
            to.push_back(engine::partnerHandle(f.type, c->spec.points[std::size_t(f.anchor)], to[lead], start));
    }
    m_command->setDestination(std::move(to));
    m_command->redo();
    m_moved = true;
}

bool PointDrag::commit()
{
    if (!m_command)
        return false;
    std::unique_ptr<MovePointsCommand> command = std::move(m_command);
    const CurveId id = command->curve();
    if (command->isObsolete()) {  // back home: nothing happened, and no entry says otherwise
        if (m_moved)
            command->undo();
        m_document.endLiveEdit(id);
        return false;
    }
    command->skipNextRedo();  // the document already shows the result
    m_document.undoStack().push(command.release());
    m_document.endLiveEdit(id);
    return true;
}

void PointDrag::cancel()
{
    if (!m_command)
        return;
    std::unique_ptr<MovePointsCommand> command = std::move(m_command);
    if (m_moved && m_document.curve(command->curve()))
        command->undo();
    m_document.endLiveEdit(command->curve());
}

}  // namespace curves::model
