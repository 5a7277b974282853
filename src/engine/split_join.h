#pragma once
// Cutting a curve in two and joining two into one, keeping the shape wherever the kind allows:
// Bézier curves split exactly anywhere; B-splines exactly at a joint (as B-splines: the parts
// have clamped uniform knots again) and, mid-span, exactly as Bézier curves; natural, function
// and Hermite curves exactly at a point (natural and function parts are clamped at the cut to
// the curve's derivative there); Catmull-Rom, cardinal and polynomial parts re-solve their ends.

#include "engine/piecewise_curve.h"

#include <optional>
#include <string>
#include <vector>

namespace curves::engine {

struct SplitResult {
    enum class Fidelity {
        Exact,          // each part is the original's piece, in its own kind
        ExactAsBezier,  // each part is the original's piece, as a Bézier curve
        EndsReshaped,   // the parts keep the kind; it re-solves them near the cut
    };
    std::vector<CurveSpec> parts;  // two for an open curve; one, opened at the cut, for a closed one
    Fidelity fidelity = Fidelity::Exact;
};

// At control point `index`: an interpolating curve's point (not an end of an open curve), a
// Bézier anchor, or for a B-spline the joint where that control point pulls hardest. Nothing when
// the point cannot cut the curve (an end, a Bézier handle, too few segments).
[[nodiscard]] std::optional<SplitResult> splitAtPoint(const CurveSpec& spec, const PiecewiseCurve& curve, int index);

// At the place (segment, t) of the solved curve.
[[nodiscard]] std::optional<SplitResult> splitAtPlace(const CurveSpec& spec, const PiecewiseCurve& curve, int segment,
                                                      double t);

// The control points of the clamped uniform cubic B-spline that traces `curve` (a B-spline)
// between its joints `from` < `to` (past the last joint of a closed curve counting on around).
[[nodiscard]] std::vector<Vec3> bsplineBetweenJoints(const PiecewiseCurve& curve, int from, int to);

// `first` then `second`, the end of the first and the start of the second merged into one point
// (their midpoint; Bézier handles there move with it, Hermite tangents average). Both open and of
// one kind; the result takes the first's options and end conditions at its start, the second's
// at its end. Nothing, with `why` set, when they cannot join.
[[nodiscard]] std::optional<CurveSpec> joined(const CurveSpec& first, const CurveSpec& second, std::string* why = nullptr);

}  // namespace curves::engine
