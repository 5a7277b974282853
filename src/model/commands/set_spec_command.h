#pragma once
// Replaces a curve's whole spec (a kind conversion, a reversal): the only command that stores
// both point lists, for the edits that really rewrite them.

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

class SetSpecCommand final : public QUndoCommand {
public:
    SetSpecCommand(Document& document, CurveId curve, engine::CurveSpec to, const QString& text,
                   QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    CurveId m_curve;
    engine::CurveSpec m_from, m_to;
};

}  // namespace curves::model
