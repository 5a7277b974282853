#pragma once
// Moves a curve to another row of the document's order (drawing order and the Curves list).

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

class MoveCurveCommand final : public QUndoCommand {
public:
    MoveCurveCommand(Document& document, CurveId curve, int toRow, const QString& text);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    CurveId m_curve;
    int m_from, m_to;
};

}  // namespace curves::model
