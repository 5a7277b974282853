#pragma once
// A drag of points or of one Hermite tangent, shown live but kept off the undo stack until it
// ends (QCAD's live preview): every move applies through the command the undo entry will hold,
// so the curve re-solves and every view follows; commit() pushes that one entry (none when the
// points are back where they started); cancel(), or destruction before commit, puts the points
// back and leaves the undo stack exactly as it was, redo history included. (Pushing a command on
// each move, even one that later becomes obsolete, would discard the redo history at once.)

#include "model/commands/move_points_command.h"

#include <memory>
#include <span>

namespace curves::model {

class PointDrag {
public:
    // A point the drag moves by the rule of a Bézier node rather than by the user: a handle
    // carried with its dragged anchor, or the partner handle a smooth or symmetric node turns.
    struct Follower {
        enum class Rule { Carried, Partner };
        Rule rule = Rule::Carried;
        int lead = 0;      // the dragged point it follows: a position in the user's indices
        int anchor = -1;   // Partner: the node's anchor (a point index; it does not move)
        engine::NodeType type = engine::NodeType::Corner;
    };
    // The command's indices are the user's, then one per follower, in that order.
    PointDrag(Document& document, std::unique_ptr<MovePointsCommand> command, std::vector<Follower> followers = {});
    ~PointDrag();
    PointDrag(const PointDrag&) = delete;
    PointDrag& operator=(const PointDrag&) = delete;

    [[nodiscard]] CurveId curve() const noexcept;
    // The points the user drags (followers not included) and where they started.
    [[nodiscard]] std::span<const int> indices() const noexcept;
    [[nodiscard]] std::span<const engine::Vec3> starts() const noexcept;

    void moveTo(std::vector<engine::Vec3> to);  // one position per dragged point, in indices() order
    // True if an undo entry was pushed. The drag is over either way.
    bool commit();
    void cancel();
    [[nodiscard]] bool isActive() const noexcept { return m_command != nullptr; }

private:
    Document& m_document;
    std::unique_ptr<MovePointsCommand> m_command;
    std::vector<Follower> m_followers;
    std::size_t m_userCount = 0;
    bool m_moved = false;
};

}  // namespace curves::model
