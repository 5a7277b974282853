#include "model/commands/set_properties_command.h"

#include "model/commands/command_ids.h"

namespace curves::model {

SetPropertiesCommand::SetPropertiesCommand(Document& document, CurveId curve, const CurveProperties& to,
                                           quint64 gesture, const QString& text)
    : QUndoCommand(text), m_document(document), m_curve(curve), m_from(propertiesOf(document.curve(curve)->spec)),
      m_to(to), m_gesture(gesture)
{
    setObsolete(m_from == m_to);
}

void SetPropertiesCommand::redo()
{
    m_document.setProperties(m_curve, m_to);
}

void SetPropertiesCommand::undo()
{
    m_document.setProperties(m_curve, m_from);
}

int SetPropertiesCommand::id() const
{
    return SetPropertiesId;
}

bool SetPropertiesCommand::mergeWith(const QUndoCommand* other)
{
    const auto& o = static_cast<const SetPropertiesCommand&>(*other);
    if (m_gesture == 0 || o.m_gesture != m_gesture || o.m_curve != m_curve)
        return false;
    m_to = o.m_to;
    setText(o.text());  // "Set tension to 0.50": the latest value
    setObsolete(m_to == m_from);
    return true;
}

}  // namespace curves::model
