#pragma once
// Cubic B-spline spans as exact Bézier segments, by blossoming (Ramshaw; de Boor's algorithm with
// a different argument per level). One routine serves every knot vector; the uniform closed form
// (p0 = (P0 + 4P1 + P2)/6, c1 = (2P1 + P2)/3, ...) is its test oracle.

#include "engine/bezier.h"

namespace curves::engine {

// Span [knots[2], knots[3]] of the cubic B-spline with control points P[0..3] and the six knots
// that affect it. Requires knots[3] > knots[2] and non-decreasing knots.
[[nodiscard]] CubicBezier bsplineSpan(const Vec3 (&P)[4], const double (&knots)[6]);

// Open: clamped uniform knot vector 0,0,0,0,1,...,n-3,n-3,n-3,n-3 (n-3 spans). Closed: periodic
// uniform knots, segment i shaped by P_i..P_{i+3} (indices mod n).
[[nodiscard]] CubicBezier bsplineSegment(const CurveSpec& spec, int segment);

}  // namespace curves::engine
