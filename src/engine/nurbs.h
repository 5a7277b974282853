#pragma once
// General NURBS curves (any degree, any knot vector, rational or not), as CAD files carry them
// (DXF's SPLINE), turned into cubic Bézier pieces: a non-rational spline of degree 1 to 3 exactly
// (Bézier extraction by knot insertion, then exact degree elevation), others within a tolerance
// (each rational or higher-degree Bézier segment replaced by cubic Hermite pieces matching its
// points and derivatives at their ends, split until the deviation is small enough).
// Piegl & Tiller, The NURBS Book, 2nd ed.: A5.1 (knot insertion), A5.6 (decomposition).

#include "engine/bezier.h"

#include <optional>
#include <string>
#include <vector>

namespace curves::engine {

struct Nurbs {
    int degree = 3;
    std::vector<double> knots;    // points.size() + degree + 1 of them, non-decreasing
    std::vector<Vec3> points;     // the control points
    std::vector<double> weights;  // none (all 1), or one per control point, each > 0
};

// Why the curve cannot be drawn ("12 knots, expected 11 for 7 control points of degree 3"), or nothing.
[[nodiscard]] std::optional<std::string> nurbsProblem(const Nurbs& curve);

// A point of the curve at parameter u (de Boor), for tests and checks.
[[nodiscard]] Vec3 nurbsPoint(const Nurbs& curve, double u);

struct NurbsCubics {
    std::vector<CubicBezier> pieces;  // end to end over the knot domain [knots[degree], knots[n]]
    bool exact = true;                // false: within the tolerance only
    double maxError = 0.0;            // of the approximated pieces, measured at 16 parameters each
};
// Requires !nurbsProblem(curve). Segments of zero length are left out.
[[nodiscard]] NurbsCubics nurbsToCubics(const Nurbs& curve, double tolerance);

}  // namespace curves::engine
