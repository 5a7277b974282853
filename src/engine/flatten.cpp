#include "engine/analysis.h"

#include <algorithm>

namespace curves::engine {


std::vector<Vec3> flatten(const PiecewiseCurve& curve, double tolerance)
{
    const auto& pieces = curve.bezier();
    std::vector<Vec3> polyline;
    if (pieces.empty())
        return polyline;
    // the control points lie within the tolerance, so the curve does (convex hull property)
    const double tol = std::max(tolerance, 1e-12);
    polyline.reserve(pieces.size() * 4 + 1);
    polyline.push_back(pieces.front().p0);
    for (const CubicBezier& z : pieces)
        flattenPiece(z, tol, [&polyline](const Vec3& p) { polyline.push_back(p); });
    return polyline;
}

}  // namespace curves::engine
