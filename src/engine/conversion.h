#pragma once
// Editing operations on specs that depend on the solved curve: converting between kinds,
// reversing, and inserting a point on the curve. Pure functions; the model wraps them in commands.

#include "engine/piecewise_curve.h"

#include <optional>

namespace curves::engine {

// `spec` as another kind. To Bézier: the solved curve's exact pieces (anchor, control, control,
// anchor, ...), so the shape is kept exactly (within approximationError() for a polynomial above
// degree 3). From Bézier: its anchors become the points. Hermite targets take their tangents from
// the curve (exact for curves that are C1 in t: uniform natural, Catmull-Rom, cardinal, Bézier
// with smooth joints). Graph targets keep the points and open the curve; the result may fail
// validation (x not increasing), which the caller shows, as for any edit.
[[nodiscard]] CurveSpec convertedSpec(const CurveSpec& spec, const PiecewiseCurve& curve, CurveKind target);

// The same curve traversed the other way: points (and Hermite tangents, negated) reversed, end
// conditions swapped. Graph kinds cannot be reversed (x must increase): nothing is returned.
[[nodiscard]] std::optional<CurveSpec> reversedSpec(const CurveSpec& spec);

// The same curve moved by `offset`: every point moves, tangents and end conditions (directions)
// stay. Every kind is invariant under translation, so the curve moves exactly.
[[nodiscard]] CurveSpec translatedSpec(CurveSpec spec, const Vec3& offset);

// The spec with a point inserted on the curve at (segment, t), and the index it got. Bézier
// curves are split exactly (de Casteljau: the segment's two controls change and an anchor with
// two controls is inserted, so the shape is unchanged); interpolating kinds get the curve point
// as a new control point between the segment's end points (Hermite: with the curve's tangent),
// B-splines a control point there.
struct PointInsertion {
    CurveSpec spec;
    int index = 0;  // the new point (for Bézier: the new anchor)
};
[[nodiscard]] PointInsertion insertedOnCurve(const CurveSpec& spec, const PiecewiseCurve& curve, int segment, double t);

}  // namespace curves::engine
