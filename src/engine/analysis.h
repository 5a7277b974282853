#pragma once
// Geometry of a solved curve: curvature, arc length, bounds, nearest point, flattening.
// All functions are pure, never return NaN or Inf, and state their accuracy.

#include "engine/piecewise_curve.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <span>
#include <vector>

namespace curves::engine {

// Signed curvature (x'y'' - y'x'') / |P'|³ of a 2-D curve (positive where it turns left), or the
// magnitude |P' x P''| / |P'|³ of a 3-D one. Where the tangent vanishes (a cusp) it is undefined
// and 0 is returned.
[[nodiscard]] double curvature(const PiecewiseCurve& curve, int segment, double t);

// The space curve's Frenet quantities (any dimension; a plane curve has torsion 0 and its normal
// in the plane). Torsion (P' x P'') . P''' / |P' x P''|²: how fast the curve leaves its osculating
// plane, positive for a right-handed helix. The principal normal (P' x P'') x P', unit length,
// points to the centre of curvature. Where P' x P'' vanishes (a straight stretch, an inflection,
// a cusp) neither is defined, and 0 (a zero vector) is returned.
[[nodiscard]] double torsion(const PiecewiseCurve& curve, int segment, double t);
[[nodiscard]] Vec3 principalNormal(const PiecewiseCurve& curve, int segment, double t);

// The largest |curvature| and |torsion| along the curve, from `samplesPerSegment` parameters per
// segment (at most maxExtremeSamples), ends included (between samples a cubic's curvature changes
// smoothly, so 33 samples find the maxima to a few per cent; tests state the bound they check).
// Torsion is unbounded where a curve straightens (a natural spline's free ends, inflections), so
// it is taken only where the segment bends: curvature at least torsionCurvatureFloor of the
// segment's largest.
inline constexpr int maxExtremeSamples = 129;
inline constexpr double torsionCurvatureFloor = 0.25;
struct CurvatureExtremes {
    double maxCurvature = 0.0;  // of |kappa|
    double maxTorsion = 0.0;    // of |tau|
    double maxCurvatureAt = 0.0;  // one segment's: the sample's t where |kappa| is largest
};
[[nodiscard]] CurvatureExtremes curvatureExtremes(const PiecewiseCurve& curve, int samplesPerSegment = 33);
[[nodiscard]] CurvatureExtremes curvatureExtremes(const PiecewiseCurve& curve, int segment, int samples);
// Where in [lo, hi] of `segment` the curvature peaks: |kappa| for sign 0, kappa for +1, -kappa
// for -1 (the least signed curvature). Golden-section search from a bracket around a sampled
// extreme (where the function is unimodal), to 1e-12 in t, the bracket's ends compared too.
[[nodiscard]] double curvaturePeak(const PiecewiseCurve& curve, int segment, double lo, double hi, int sign = 0);

// Arc length of one segment and of the whole curve: adaptive 8-point Gauss-Legendre on |P'(t)|,
// to 1e-12 relative per segment (so the total is within 1e-9 relative; see tests).
[[nodiscard]] double arcLength(const PiecewiseCurve& curve, int segment);
[[nodiscard]] double arcLength(const PiecewiseCurve& curve);
// Along the curve between two places, in either order (forwards from the earlier to the later:
// on a closed curve, the way that does not pass its start), to the same accuracy.
[[nodiscard]] double arcLength(const PiecewiseCurve& curve, int segmentA, double tA, int segmentB, double tB);

// An axis-aligned box; a default one is empty (it contains nothing, and including a point makes
// it that point).
struct Box {
    Vec3 min = Vec3::Constant(std::numeric_limits<double>::infinity());
    Vec3 max = Vec3::Constant(-std::numeric_limits<double>::infinity());
    [[nodiscard]] bool isEmpty() const { return !(min.array() <= max.array()).all(); }
    [[nodiscard]] bool contains(const Vec3& p, double slack = 0.0) const
    {
        return (p.array() >= min.array() - slack).all() && (p.array() <= max.array() + slack).all();
    }
    void include(const Vec3& p)
    {
        min = min.cwiseMin(p);
        max = max.cwiseMax(p);
    }
    void include(const Box& b)
    {
        if (!b.isEmpty()) {
            include(b.min);
            include(b.max);
        }
    }
};
// Tight bounding box from the roots of each coordinate's derivative (exact for Bézier pieces;
// for an approximated polynomial, within approximationError()). No pieces: an empty box.
[[nodiscard]] Box boundingBox(const PiecewiseCurve& curve);
[[nodiscard]] Box boundingBox(std::span<const CubicBezier> pieces);
[[nodiscard]] Box boundingBox(std::span<const Vec3> points);
// The box of the pieces' control points: it holds the curve (convex hull property), is at most
// a little larger than the tight box, and costs no root finding (the canvas's repaint bounds).
[[nodiscard]] Box controlBox(std::span<const CubicBezier> pieces);

struct CurvePosition {
    int segment = 0;
    double t = 0.0;
    double distance = 0.0;
    Vec3 point = Vec3::Zero();
};
// The point of the curve nearest to `query`: per segment, the sign of (P - q) . P' sampled 25
// times, each minimum it brackets refined by Newton's method safeguarded by bisection (and
// sampled distance minima by Newton, for a pair of roots between two samples), segments pruned
// by their control hull. With an `ignoredAxis` (0, 1 or 2),
// distances leave that coordinate out: a 3-D curve as a view shows it (2 from the top, 1 from
// the front, 0 from the right). Empty curve: nothing.
[[nodiscard]] std::optional<CurvePosition> nearestPoint(const PiecewiseCurve& curve, const Vec3& query,
                                                        int ignoredAxis = -1);

// A polyline within `tolerance` of the drawn pieces (adaptive halving until both controls lie
// within tolerance of the chord), from the first point to the last.
[[nodiscard]] std::vector<Vec3> flatten(const PiecewiseCurve& curve, double tolerance);

// The same for one piece: visit(point) for each vertex after z.p0, ending with z.p3. Halving stops
// at depth 16, where a piece is 1/65536 of the original. The piece lies within `tolerance` of the
// polyline (its control points do: the convex hull property).
template <typename Visit>
void flattenPiece(const CubicBezier& z, double tolerance, Visit&& visit, int depth = 0);

// --- implementation ---

[[nodiscard]] inline double squaredDistanceToChord(const Vec3& p, const Vec3& a, const Vec3& b)
{
    const Vec3 chord = b - a;
    const double length2 = chord.squaredNorm();
    if (length2 == 0.0)
        return (p - a).squaredNorm();
    const double s = std::clamp((p - a).dot(chord) / length2, 0.0, 1.0);
    return (p - (a + s * chord)).squaredNorm();
}

[[nodiscard]] inline double distanceToChord(const Vec3& p, const Vec3& a, const Vec3& b)
{
    return std::sqrt(squaredDistanceToChord(p, a, b));
}

namespace detail {
template <typename Visit>
void flattenPieceSquared(const CubicBezier& z, double tolerance2, Visit& visit, int depth)
{
    if (depth >= 16 || (squaredDistanceToChord(z.c1, z.p0, z.p3) <= tolerance2 && squaredDistanceToChord(z.c2, z.p0, z.p3) <= tolerance2)) {
        visit(z.p3);
        return;
    }
    const auto [left, right] = z.split(0.5);
    flattenPieceSquared(left, tolerance2, visit, depth + 1);
    flattenPieceSquared(right, tolerance2, visit, depth + 1);
}
}  // namespace detail

template <typename Visit>
void flattenPiece(const CubicBezier& z, double tolerance, Visit&& visit, int depth)
{
    detail::flattenPieceSquared(z, tolerance * tolerance, visit, depth);  // squared: no square roots
}

}  // namespace curves::engine
