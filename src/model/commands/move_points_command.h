#pragma once
// Moves points (or Hermite tangents) of one curve to new positions: one undo entry. A 2-D curve's
// points keep z = 0. A drag builds one of these and moves it live through PointDrag before it is
// pushed (model/point_drag.h).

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
    void apply(const std::vector<engine::Vec3>& values);

    Document& m_document;
    CurveId m_curve;
    Target m_target;
    std::vector<int> m_indices;
    std::vector<engine::Vec3> m_from, m_to;
    bool m_flat = false;  // a 2-D curve: z stays 0
    bool m_skipRedo = false;
};

}  // namespace curves::model
