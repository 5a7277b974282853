#include "model/commands/remove_curve_command.h"

namespace curves::model {

RemoveCurveCommand::RemoveCurveCommand(Document& document, CurveId curve, const QString& text, QUndoCommand* parent)
    : QUndoCommand(text, parent), m_document(document), m_id(curve)
{
}

void RemoveCurveCommand::redo()
{
    m_row = m_document.rowOf(m_id);
    m_curve = m_document.takeCurve(m_id);
}

void RemoveCurveCommand::undo()
{
    m_document.insertCurve(m_curve, m_row);
}

}  // namespace curves::model
