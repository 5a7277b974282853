#pragma once
// Geometry of a solved curve: curvature, arc length, bounds, nearest point, flattening.
// All functions are pure, never return NaN or Inf, and state their accuracy.

#include "engine/piecewise_curve.h"

#include <optional>
#include <vector>

namespace curves::engine {

// Signed curvature (x'y'' - y'x'') / |P'|³ of a 2-D curve (positive where it turns left), or the
// magnitude |P' x P''| / |P'|³ of a 3-D one. Where the tangent vanishes (a cusp) it is undefined
// and 0 is returned.
[[nodiscard]] double curvature(const PiecewiseCurve& curve, int segment, double t);

// Arc length of one segment and of the whole curve: adaptive 8-point Gauss-Legendre on |P'(t)|,
// to 1e-12 relative per segment (so the total is within 1e-9 relative; see tests).
[[nodiscard]] double arcLength(const PiecewiseCurve& curve, int segment);
[[nodiscard]] double arcLength(const PiecewiseCurve& curve);

struct Box {
    Vec3 min = Vec3::Zero(), max = Vec3::Zero();
    [[nodiscard]] bool contains(const Vec3& p, double slack = 0.0) const
    {
        return (p.array() >= min.array() - slack).all() && (p.array() <= max.array() + slack).all();
    }
};
// Tight bounding box from the roots of each coordinate's derivative (exact for Bézier pieces;
// for an approximated polynomial, within approximationError()). Empty curve: a zero box.
[[nodiscard]] Box boundingBox(const PiecewiseCurve& curve);

struct CurvePosition {
    int segment = 0;
    double t = 0.0;
    double distance = 0.0;
    Vec3 point = Vec3::Zero();
};
// The point of the curve nearest to `query`: per segment, 9 samples refined by Newton's method on
// (P - q) . P' = 0, segments pruned by their control hull. With `inPlane`, distances are measured
// in x and y only (a 3-D curve seen from above, as the canvas shows it). Empty curve: nothing.
[[nodiscard]] std::optional<CurvePosition> nearestPoint(const PiecewiseCurve& curve, const Vec3& query,
                                                        bool inPlane = false);

// A polyline within `tolerance` of the drawn pieces (adaptive halving until both controls lie
// within tolerance of the chord), from the first point to the last.
[[nodiscard]] std::vector<Vec3> flatten(const PiecewiseCurve& curve, double tolerance);

}  // namespace curves::engine
