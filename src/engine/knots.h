#pragma once
// Knot spacing of parametric splines (docs/engine.md, "Parameterization"):
// h_i = 1 (uniform), |p_{i+1} - p_i| (chordal) or sqrt(|p_{i+1} - p_i|) (centripetal).

#include "engine/curve_spec.h"

#include <cmath>
#include <vector>

namespace curves::engine {

[[nodiscard]] inline double knotInterval(const Vec3& from, const Vec3& to, Parameterization p)
{
    switch (p) {
    case Parameterization::Uniform: return 1.0;
    case Parameterization::Chordal: return (to - from).norm();
    case Parameterization::Centripetal: return std::sqrt((to - from).norm());
    }
    return 1.0;
}

// The n-1 intervals of an open curve, or n for a closed one (the last from p_{n-1} back to p_0).
[[nodiscard]] std::vector<double> knotIntervals(const std::vector<Vec3>& points, bool closed,
                                                Parameterization p);

}  // namespace curves::engine
