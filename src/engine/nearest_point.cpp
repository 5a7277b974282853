#include "engine/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curves::engine {

namespace {

constexpr int samplesPerSegment = 9;
constexpr int newtonSteps = 12;

// Distance from q to the box around a segment's control points: a lower bound for the segment.
double hullDistance(std::span<const CubicBezier> pieces, const Vec3& q, const Vec3& mask)
{
    Vec3 lo = pieces.front().p0, hi = lo;
    for (const CubicBezier& z : pieces)
        for (const Vec3* p : {&z.p0, &z.c1, &z.c2, &z.p3}) {
            lo = lo.cwiseMin(*p);
            hi = hi.cwiseMax(*p);
        }
    const Vec3 outside = (lo - q).cwiseMax(q - hi).cwiseMax(Vec3::Zero());
    return outside.cwiseProduct(mask).norm();
}

// Newton's method on f(t) = (P(t) - q) . P'(t), kept inside [0, 1]; `mask` drops the ignored axis.
double refine(const PiecewiseCurve& c, int segment, const Vec3& q, double t, const Vec3& mask)
{
    for (int i = 0; i < newtonSteps; ++i) {
        const Vec3 r = (c.point(segment, t) - q).cwiseProduct(mask);
        const Vec3 d1 = c.derivative(segment, t).cwiseProduct(mask);
        const double f = r.dot(d1);
        const double df = d1.squaredNorm() + r.dot(c.secondDerivative(segment, t).cwiseProduct(mask));
        if (!(df > 0.0))
            break;
        const double next = std::clamp(t - f / df, 0.0, 1.0);
        if (std::abs(next - t) < 1e-15)
            return next;
        t = next;
    }
    return t;
}

void consider(const PiecewiseCurve& c, int segment, const Vec3& q, double t, const Vec3& mask, CurvePosition& best)
{
    const Vec3 p = c.point(segment, t);
    const double d = (p - q).cwiseProduct(mask).norm();
    if (d < best.distance)
        best = {segment, t, d, p};
}

}  // namespace

std::optional<CurvePosition> nearestPoint(const PiecewiseCurve& curve, const Vec3& query, int ignoredAxis)
{
    Vec3 mask = Vec3::Ones();
    if (ignoredAxis >= 0 && ignoredAxis < 3)
        mask[ignoredAxis] = 0.0;
    const int segments = curve.segmentCount();
    if (segments == 0 || !query.allFinite())
        return std::nullopt;
    CurvePosition best{0, 0.0, std::numeric_limits<double>::infinity(), Vec3::Zero()};
    for (int s = 0; s < segments; ++s)  // segment ends give an upper bound that prunes well
        consider(curve, s, query, 0.0, mask, best);
    consider(curve, segments - 1, query, 1.0, mask, best);
    for (int s = 0; s < segments; ++s) {
        if (hullDistance(curve.segmentPieces(s), query, mask) >= best.distance)
            continue;
        double sampled[samplesPerSegment];
        for (int k = 0; k < samplesPerSegment; ++k)
            sampled[k] = (curve.point(s, k / double(samplesPerSegment - 1)) - query).cwiseProduct(mask).squaredNorm();
        for (int k = 0; k < samplesPerSegment; ++k) {
            const bool localMin = (k == 0 || sampled[k] <= sampled[k - 1]) &&
                                  (k == samplesPerSegment - 1 || sampled[k] <= sampled[k + 1]);
            if (localMin)
                consider(curve, s, query, refine(curve, s, query, k / double(samplesPerSegment - 1), mask), mask, best);
        }
    }
    return best;
}

}  // namespace curves::engine
