#pragma once
// Changes the document's units and title.

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

class SetDocumentPropertiesCommand final : public QUndoCommand {
public:
    SetDocumentPropertiesCommand(Document& document, Units units, QString title, const QString& text)
        : QUndoCommand(text), m_document(document), m_fromUnits(document.project().units),
          m_toUnits(units), m_fromTitle(document.project().title), m_toTitle(std::move(title))
    {
        setObsolete(m_fromUnits == m_toUnits && m_fromTitle == m_toTitle);
    }
    void redo() override
    {
        m_document.setUnits(m_toUnits);
        m_document.setTitle(m_toTitle);
    }
    void undo() override
    {
        m_document.setUnits(m_fromUnits);
        m_document.setTitle(m_fromTitle);
    }

private:
    Document& m_document;
    Units m_fromUnits, m_toUnits;
    QString m_fromTitle, m_toTitle;
};

}  // namespace curves::model
