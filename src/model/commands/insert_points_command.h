#pragma once
// Inserts runs of points (with their Hermite tangents) into a curve; undo removes them.

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

class InsertPointsCommand final : public QUndoCommand {
public:
    InsertPointsCommand(Document& document, CurveId curve, std::vector<PointRun> runs, const QString& text,
                        QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    CurveId m_curve;
    std::vector<PointRun> m_runs;  // ascending final indices
};

}  // namespace curves::model
