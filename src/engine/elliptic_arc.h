#pragma once
// Elliptical arcs as cubic Bézier pieces within a tolerance, for the importers (SVG's A command,
// its circles and rounded rects; DXF's ARC, CIRCLE, ELLIPSE and polyline bulges). The arc is
// P(t) = centre + u cos t + v sin t for t from `start` to `start + sweep` (radians, either sign),
// in any plane of space. Each piece spans at most 90° and is short enough that its cubic
// (controls k = 4/3 tan(step/4) along the tangents, exact at both ends and tangent there) stays
// within `tolerance` of the ellipse: the radial error is about 2.4e-5 r step^6 for r the larger
// semi-axis (2.7e-4 r at 90°).

#include "engine/bezier.h"

#include <vector>

namespace curves::engine {

struct EllipticArc {
    Vec3 centre = Vec3::Zero();
    Vec3 u = Vec3::UnitX();  // to the point at t = 0
    Vec3 v = Vec3::UnitY();  // to the point at t = 90°
    double start = 0.0, sweep = 0.0;

    [[nodiscard]] Vec3 point(double t) const;
};

// The pieces of the arc; none for a sweep of 0. Ends are the arc's own (the caller may set them
// to exact end points it knows).
[[nodiscard]] std::vector<CubicBezier> arcCubics(const EllipticArc& arc, double tolerance);

}  // namespace curves::engine
