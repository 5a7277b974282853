#include "model/commands/set_spec_command.h"

namespace curves::model {

SetSpecCommand::SetSpecCommand(Document& document, CurveId curve, engine::CurveSpec to, const QString& text,
                               QUndoCommand* parent)
    : QUndoCommand(text, parent), m_document(document), m_curve(curve), m_from(document.curve(curve)->spec),
      m_to(std::move(to))
{
    setObsolete(m_from == m_to);
}

void SetSpecCommand::redo()
{
    m_document.setSpec(m_curve, m_to);
}

void SetSpecCommand::undo()
{
    m_document.setSpec(m_curve, m_from);
}

}  // namespace curves::model
