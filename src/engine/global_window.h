#pragma once
// A global spline (natural, function) after a few of its points moved: only the tangents within
// reach of the move are solved again, the rest of the curve is kept. Exact to a stated bound.
//
// The tangent system A D = r (global_spline.h) has every row's off-diagonals summing to at most
// half its diagonal, whatever the knots: A = diag(A)(I - N) with ||N||_inf <= 1/2, and N^k has
// bandwidth k, so |(A^-1)_ij| <= 2^-|i-j| * 2 / |A_jj|. Moving points [a, b] changes rows
// a-1 .. b+1 only; with the old solution's residual there, the new solution differs from the old
// by at most 2 S 2^-d at distance d from those rows, S = sum |residual_j| / |A_jj| (max norm).
// So rows beyond K = log2(3 h_max S / tolerance) of the change keep their tangents, the window
// is solved with them as fixed boundary values, and every control point is within `tolerance`
// of what the full solve gives, tolerance = relativeTolerance times the extent of the points.
// The tangents are kept beside the segments (24 bytes a point, only for a curve being edited):
// read back from the control points they would lose all precision where a tiny knot interval
// meets large coordinates.

#include "engine/bezier.h"
#include "engine/local_spline.h"

#include <optional>
#include <vector>

namespace curves::engine {

// What the windowed solve keeps about the whole curve between edits: the solution and, for the
// bound, the largest knot interval and the points' bounding box (found once in O(n), then only
// ever grown, so they stay upper bounds).
struct GlobalWindowState {
    std::vector<Vec3> tangents;  // D_i, one a point; empty until a full solve keeps them
    bool measured = false;
    double maxInterval = 0.0;
    Vec3 low = Vec3::Zero(), high = Vec3::Zero();
};

inline constexpr double windowRelativeTolerance = 1e-15;

// After points [first, last] of a natural or function spec moved, and nothing else changed (the
// spec is otherwise valid, validatePoints() passed): updates `segments` and `state`, the previous
// solution, and says which segments it rewrote (wrapping on closed curves). Nothing when the state
// holds no tangents, the window would reach over the whole curve or a value is not finite: solve
// the curve whole then.
[[nodiscard]] std::optional<SegmentRange> resolveGlobalWindow(const CurveSpec& spec, std::vector<CubicBezier>& segments,
                                                              int first, int last, GlobalWindowState& state);

}  // namespace curves::engine
