#pragma once
// Moves points (or Hermite tangents) of one curve to new positions: one undo entry. A plane
// curve moved out of its plane (a point or tangent given z != 0, say by a drag in the Front view)
// becomes 3-D in the same entry, and flat again on undo; a graph kind (function, polynomial) stays
// in the plane, z = 0. A drag builds one of these and moves it live through PointDrag before it
// is pushed (model/point_drag.h).

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

class MovePointsCommand final : public QUndoCommand {
public:
    enum class Target { Points, Tangents };
    MovePointsCommand(Document& document, CurveId curve, Target target, std::vector<int> indices,
                      std::vector<engine::Vec3> to, const QString& text);

    void redo() override;
    void undo() override;

    [[nodiscard]] CurveId curve() const noexcept { return m_curve; }
    [[nodiscard]] const std::vector<int>& indices() const noexcept { return m_indices; }
    [[nodiscard]] const std::vector<engine::Vec3>& from() const noexcept { return m_from; }
    // For a live drag: a new destination (obsolete when it is the start), and a first redo() that
    // does nothing because the document already shows it.
    void setDestination(std::vector<engine::Vec3> to);
    void skipNextRedo() noexcept { m_skipRedo = true; }

private:
    void apply(const std::vector<engine::Vec3>& values, int dimension);

    Document& m_document;
    CurveId m_curve;
    Target m_target;
    std::vector<int> m_indices;
    std::vector<engine::Vec3> m_from, m_to;
    int m_dimension = 2;         // the curve's before the move
    bool m_mayLeavePlane = false;  // a plane curve that is not a graph
    bool m_raises = false;       // the move takes it out of the plane: 3-D after redo
    QString m_text;
    bool m_skipRedo = false;
};

}  // namespace curves::model
