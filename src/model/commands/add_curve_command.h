#pragma once
// Adds a curve at a row; undo takes it out again (keeping its id for the next redo).

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

class AddCurveCommand final : public QUndoCommand {
public:
    AddCurveCommand(Document& document, CurveData curve, int row, const QString& text);
    void redo() override;
    void undo() override;
    [[nodiscard]] CurveId curveId() const noexcept { return m_curve.id; }

private:
    Document& m_document;
    CurveData m_curve;
    int m_row;
};

}  // namespace curves::model
