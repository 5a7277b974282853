#pragma once
// The benchmarks' shared data: 2-D points on a smooth random path (fixed seed), as specs.

#include "engine/curve_spec.h"

#include <vector>

namespace curves::bench {

// n points, steps of 1..3 units turning at most one radian; the same points for a given n.
[[nodiscard]] const std::vector<engine::Vec3>& smoothPath(int n);

// A natural spline spec with chordal knots over smoothPath(n).
[[nodiscard]] engine::CurveSpec naturalSpec(int n, bool closed);

// Chordal knots u_0 = 0, u_{i+1} = u_i + |p_{i+1} - p_i| (closed: one more, back to p_0).
[[nodiscard]] std::vector<double> chordalKnots(const std::vector<engine::Vec3>& points, bool closed);

inline constexpr int samplesPerSegment = 16;

}  // namespace curves::bench
