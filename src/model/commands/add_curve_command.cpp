#include "model/commands/add_curve_command.h"

namespace curves::model {

AddCurveCommand::AddCurveCommand(Document& document, CurveData curve, int row, const QString& text)
    : QUndoCommand(text), m_document(document), m_curve(std::move(curve)), m_row(row)
{
    if (!m_curve.id.isValid())
        m_curve.id = document.allocateId();
}

void AddCurveCommand::redo()
{
    m_document.insertCurve(m_curve, m_row);
}

void AddCurveCommand::undo()
{
    m_curve = m_document.takeCurve(m_curve.id);
}

}  // namespace curves::model
