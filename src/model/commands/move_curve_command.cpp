#include "model/commands/move_curve_command.h"

namespace curves::model {

MoveCurveCommand::MoveCurveCommand(Document& document, CurveId curve, int toRow, const QString& text)
    : QUndoCommand(text), m_document(document), m_curve(curve), m_from(document.rowOf(curve)), m_to(toRow)
{
    setObsolete(m_from == m_to);
}

void MoveCurveCommand::redo()
{
    m_document.moveCurve(m_curve, m_to);
}

void MoveCurveCommand::undo()
{
    m_document.moveCurve(m_curve, m_from);
}

}  // namespace curves::model
