#pragma once
// How smoothly a curve's segments meet: at each joint, the gap between the two ends, the angle
// between the tangents and the jump of the curvature vector, and from them the geometric
// continuity G0 (the ends meet), G1 (and the tangent directions agree) or G2 (and the curvature
// vectors agree). Geometric, not parametric: a Bézier chain whose handles are collinear but of
// different lengths is G1 though not C1. The curvature vector (P'' - (P''.T) T) / |P'|^2, with
// T = P' / |P'|, points to the centre of curvature with length kappa, in 2-D and in 3-D alike.

#include "engine/piecewise_curve.h"

#include <vector>

namespace curves::engine {

struct ContinuityTolerances {
    double gap = 1e-9;        // relative to the curve's size (its control box diagonal)
    double angle = 1e-6;      // radians
    double curvature = 1e-6;  // relative to the larger of the two curvatures
};

struct Joint {
    enum class Level { None, G0, G1, G2 };  // None: the ends do not meet
    int before = 0, after = 0;              // the segments meeting: `before` ends (t = 1), `after` starts (t = 0)
    double gap = 0.0;                       // |P_before(1) - P_after(0)|
    double angle = 0.0;                     // radians between the tangents; 0 where one vanishes (a cusp)
    bool tangentsDefined = true;            // false where either tangent vanishes: no G1 then
    double curvatureBefore = 0.0, curvatureAfter = 0.0;  // |kappa| at either side
    double curvatureJump = 0.0;  // |k_before - k_after| / max(|k_before|, |k_after|), 0 where both are 0
    Level level = Level::G0;
};

// Every joint of the curve in order: between segments i-1 and i for i = 1 .. n-1, and for a
// closed curve the wrap from the last segment to the first at the end. No NaN: where a value is
// undefined it is 0 (and the level says what holds).
[[nodiscard]] std::vector<Joint> joints(const PiecewiseCurve& curve, const ContinuityTolerances& tolerances = {});

}  // namespace curves::engine
