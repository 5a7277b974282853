#pragma once
// Removes a curve; undo puts it back at its row with the same id and everything it had.

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

class RemoveCurveCommand final : public QUndoCommand {
public:
    RemoveCurveCommand(Document& document, CurveId curve, const QString& text, QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    CurveId m_id;
    CurveData m_curve;
    int m_row = 0;
};

}  // namespace curves::model
