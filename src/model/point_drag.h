#pragma once
// A drag of points or of one Hermite tangent, shown live but kept off the undo stack until it
// ends (QCAD's live preview): every move applies through the command the undo entry will hold,
// so the curve re-solves and every view follows; commit() pushes that one entry (none when the
// points are back where they started); cancel(), or destruction before commit, puts the points
// back and leaves the undo stack exactly as it was, redo history included. (Pushing a command on
// each move, even one that later becomes obsolete, would discard the redo history at once.)

#include "model/commands/move_points_command.h"

#include <memory>

namespace curves::model {

class PointDrag {
public:
    PointDrag(Document& document, std::unique_ptr<MovePointsCommand> command);
    ~PointDrag();
    PointDrag(const PointDrag&) = delete;
    PointDrag& operator=(const PointDrag&) = delete;

    [[nodiscard]] CurveId curve() const noexcept;
    [[nodiscard]] const std::vector<int>& indices() const noexcept;
    [[nodiscard]] const std::vector<engine::Vec3>& starts() const noexcept;

    void moveTo(std::vector<engine::Vec3> to);  // one position per dragged point, in indices() order
    // True if an undo entry was pushed. The drag is over either way.
    bool commit();
    void cancel();
    [[nodiscard]] bool isActive() const noexcept { return m_command != nullptr; }

private:
    Document& m_document;
    std::unique_ptr<MovePointsCommand> m_command;
    bool m_moved = false;
};

}  // namespace curves::model
