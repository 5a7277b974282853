#pragma once
// Moves points (or Hermite tangents) of one curve to new positions. Pushing one per mouse move
// is the intended use: moves of the same gesture, curve and points merge into one undo entry,
// and a gesture that ends where it started leaves none. Gesture 0 never merges (numeric edits).

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

class MovePointsCommand final : public QUndoCommand {
public:
    enum class Target { Points, Tangents };
    MovePointsCommand(Document& document, CurveId curve, Target target, std::vector<int> indices,
                      std::vector<engine::Vec3> to, quint64 gesture, const QString& text);

    void redo() override;
    void undo() override;
    [[nodiscard]] int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document& m_document;
    CurveId m_curve;
    Target m_target;
    std::vector<int> m_indices;
    std::vector<engine::Vec3> m_from, m_to;
    quint64 m_gesture;
};

}  // namespace curves::model
