#include "engine/analysis.h"

#include <algorithm>

namespace curves::engine {

namespace {

constexpr int maxFlattenDepth = 16;

double distanceToChord(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 chord = b - a;
    const double length2 = chord.squaredNorm();
    if (length2 == 0.0)
        return (p - a).norm();
    const double s = std::clamp((p - a).dot(chord) / length2, 0.0, 1.0);
    return (p - (a + s * chord)).norm();
}

// Appends the polyline of z after its first point.
void flattenPiece(const CubicBezier& z, double tolerance, int depth, std::vector<Vec3>& out)
{
    const bool flat = distanceToChord(z.c1, z.p0, z.p3) <= tolerance &&
                      distanceToChord(z.c2, z.p0, z.p3) <= tolerance;
    if (flat || depth >= maxFlattenDepth) {
        out.push_back(z.p3);
        return;
    }
    const auto [left, right] = z.split(0.5);
    flattenPiece(left, tolerance, depth + 1, out);
    flattenPiece(right, tolerance, depth + 1, out);
}

}  // namespace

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
        flattenPiece(z, tol, 0, polyline);
    return polyline;
}

}  // namespace curves::engine
