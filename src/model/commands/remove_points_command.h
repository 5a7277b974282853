#pragma once
// Removes a set of points (and their tangents) from a curve, keeping what it removed for undo.

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

class RemovePointsCommand final : public QUndoCommand {
public:
    RemovePointsCommand(Document& document, CurveId curve, std::vector<int> indices, const QString& text,
                        QUndoCommand* parent = nullptr);
    void redo() override;
    void undo() override;

private:
    Document& m_document;
    CurveId m_curve;
    std::vector<PointRun> m_runs;  // the removed points, as contiguous runs in ascending order
};

}  // namespace curves::model
