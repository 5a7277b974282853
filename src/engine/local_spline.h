#pragma once
// Segments of the local-control kinds, one at a time, so that a moved point recomputes only the
// segments it shapes (docs/engine.md, "Locality"). All conversions to Bézier are exact.
//   hermite      fromHermite(p_i, m_i, p_{i+1}, m_{i+1})
//   catmull-rom  Barry-Goldman tangents (Yuksel, Schaefer & Keyser 2011) with knot intervals
//                d_j = knotInterval(p_j, p_{j+1}): m_1 = d_1 [(p1-p0)/d_0 - (p2-p0)/(d_0+d_1) +
//                (p2-p1)/d_1]; uniform knots give m_i = (p_{i+1} - p_{i-1}) / 2
//   cardinal     m_i = (1 - tension) / 2 (p_{i+1} - p_{i-1})
//   open ends    phantom points p_{-1} = 2 p_0 - p_1, p_n = 2 p_{n-1} - p_{n-2}
//   bezier       points 3i .. 3i+3 (closed: the last ends at points[0])
//   bspline      knot span i through blossoming (see bspline.h)
// Requires a spec that passed validate().

#include "engine/bezier.h"

namespace curves::engine {

// Segments [first, first + count), wrapping modulo the segment count of a closed curve.
struct SegmentRange {
    int first = 0;
    int count = 0;
    friend bool operator==(const SegmentRange&, const SegmentRange&) = default;
};

[[nodiscard]] CubicBezier localSegment(const CurveSpec& spec, int segment);

// The segments whose shape depends on points [firstPoint, lastPoint] (or their tangents).
[[nodiscard]] SegmentRange segmentsShapedBy(const CurveSpec& spec, int firstPoint, int lastPoint);

// Hermite tangent of point i for the catmull-rom and cardinal kinds, as used in segment i
// (outgoing) and i-1 (incoming); uniform and cardinal tangents are the same for both.
[[nodiscard]] Vec3 cardinalTangent(const CurveSpec& spec, int i);

}  // namespace curves::engine
