#include "model/point_drag.h"

namespace curves::model {

PointDrag::PointDrag(Document& document, std::unique_ptr<MovePointsCommand> command)
    : m_document(document), m_command(std::move(command))
{
}

PointDrag::~PointDrag()
{
    cancel();
}

CurveId PointDrag::curve() const noexcept
{
    return m_command->curve();
}

const std::vector<int>& PointDrag::indices() const noexcept
{
    return m_command->indices();
}

const std::vector<engine::Vec3>& PointDrag::starts() const noexcept
{
    return m_command->from();
}

void PointDrag::moveTo(std::vector<engine::Vec3> to)
{
    if (!m_command || !m_document.curve(m_command->curve()) || to.size() != m_command->indices().size())
        return;  // one position for each dragged point, or nothing moves
    m_command->setDestination(std::move(to));
    m_command->redo();
    m_moved = true;
}

bool PointDrag::commit()
{
    if (!m_command)
        return false;
    std::unique_ptr<MovePointsCommand> command = std::move(m_command);
    if (command->isObsolete()) {  // back home: nothing happened, and no entry says otherwise
        if (m_moved)
            command->undo();
        return false;
    }
    command->skipNextRedo();  // the document already shows the result
    m_document.undoStack().push(command.release());
    return true;
}

void PointDrag::cancel()
{
    if (!m_command)
        return;
    std::unique_ptr<MovePointsCommand> command = std::move(m_command);
    if (m_moved && m_document.curve(command->curve()))
        command->undo();
}

}  // namespace curves::model
