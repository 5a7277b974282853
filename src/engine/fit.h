#pragma once
// Fitting dense point sequences (digitised outlines, scans, measured profiles) with few control
// points, within a tolerance in the points' units.
//  - Bézier: Schneider's method (Graphics Gems, 1990): corners found where the direction turns by
//    more than an angle (measured over a window wider than the noise), each run between corners
//    fitted by least squares with the end tangents fixed, reparameterized by Newton's method, and
//    split at the worst point with a shared tangent (a smooth node) until within the tolerance.
//  - B-spline: the engine's cubic B-spline (uniform knots, clamped when open, periodic when
//    closed) by least squares with the points' chord-length parameters corrected towards the
//    nearest curve points; the fewest control points that meet the tolerance, found by bisection.
// Deviation is the largest distance of a point from the curve at its own parameter, which bounds
// the distance to the curve from above.

#include "engine/curve_spec.h"

#include <vector>

namespace curves::engine {

struct FitOptions {
    double tolerance = 0.01;       // the largest distance of a point from the curve
    bool closed = false;
    double cornerDegrees = 45.0;   // Bézier: a turn sharper than this is a corner
};

struct FitResult {
    CurveSpec spec;              // Bezier (with node types) or BSpline; empty points when nothing fits
    double maxDeviation = 0.0;
    int corners = 0;             // Bézier: the corners found
};

[[nodiscard]] FitResult fitBezier(const std::vector<Vec3>& points, const FitOptions& options);
[[nodiscard]] FitResult fitBSpline(const std::vector<Vec3>& points, const FitOptions& options);

}  // namespace curves::engine
