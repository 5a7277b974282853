#pragma once
// The C2 interpolating cubic spline (chapter 14.2-14.4) in O(n): solve for the tangents
// D_i = dP/du at the knots, then each segment is an exact Hermite piece.
//
// Interior rows (Δ_i = p_{i+1} - p_i, h_i the knot interval):
//   h_i D_{i-1} + 2(h_{i-1} + h_i) D_i + h_{i-1} D_{i+1} = 3(h_i Δ_{i-1}/h_{i-1} + h_{i-1} Δ_i/h_i)
// natural end 2 D_0 + D_1 = 3 Δ_0/h_0 (P'' = 0); clamped end D_0 = the given derivative;
// closed curves wrap every index (periodic C2, cyclic solve). Segment i is
//   {p_i, p_i + h_i D_i / 3, p_{i+1} - h_i D_{i+1} / 3, p_{i+1}}.
// The solve runs inside the output buffer (no other memory), which a caller may pass in to be
// reused. Requires a spec that passed validateShape(); points are checked on the way (positive
// knot intervals, z = 0 in 2-D, a finite solution), and if any check fails no segments are
// returned: validate() then says why. Cost O(n) time, 96 bytes a segment.

#include "engine/bezier.h"

#include <span>
#include <vector>

namespace curves::engine {

// The Bézier segments of a `natural` spec (knots from its parameterization). With `tangents`,
// the solution D_i is kept there too (what a windowed re-solve starts from: global_window.h).
[[nodiscard]] std::vector<CubicBezier> naturalSplineSegments(const CurveSpec& spec, std::vector<CubicBezier> storage = {},
                                                             std::vector<Vec3>* tangents = nullptr);

// The Bézier segments of a `function` spec: y(x) with knots h_i = x_{i+1} - x_i; the x controls
// sit exactly at the thirds of each interval, so x is linear in t. Tangents are d(x, y)/dx.
[[nodiscard]] std::vector<CubicBezier> functionSplineSegments(const CurveSpec& spec, std::vector<CubicBezier> storage = {},
                                                              std::vector<Vec3>* tangents = nullptr);

// The tangents D_i of a natural or function spec alone (24 bytes a point; the solve's scratch, 8
// more a point or 16 closed, is freed on return), for a writer that makes the segments a few at a
// time (piece_source.h). Empty when a knot interval is not positive or the solution not finite.
[[nodiscard]] std::vector<Vec3> globalSplineTangents(const CurveSpec& spec);

// Segment i of a natural or function spec from those tangents: bit for bit the segment
// naturalSplineSegments or functionSplineSegments gives.
[[nodiscard]] CubicBezier globalSplineSegment(const CurveSpec& spec, std::span<const Vec3> tangents, std::size_t i);

}  // namespace curves::engine
