#include "engine/analysis.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace curves::engine {

namespace {

// f is a polynomial of degree 5 on a cubic piece: its sign is sampled this often per segment, and
// each change from - to + brackets a minimum (two within 1/24 of each other are nearly equal).
constexpr int samplesPerSegment = 25;
constexpr int newtonSteps = 60;  // Newton needs a few; bisection, when it takes over, up to ~50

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

// f(t) = (P(t) - q) . P'(t), half the derivative of the squared distance, and its derivative;
// `mask` drops the ignored axis.
double slope(const PiecewiseCurve& c, int segment, const Vec3& q, double t, const Vec3& mask, double* df)
{
    const Vec3 r = (c.point(segment, t) - q).cwiseProduct(mask);
    const Vec3 d1 = c.derivative(segment, t).cwiseProduct(mask);
    if (df)
        *df = d1.squaredNorm() + r.dot(c.secondDerivative(segment, t).cwiseProduct(mask));
    return r.dot(d1);
}

// The root of f in [lo, hi], where f(lo) <= 0 <= f(hi) (a minimum of the distance): Newton's
// method, with bisection whenever a step would leave the bracket.
double refine(const PiecewiseCurve& c, int segment, const Vec3& q, double lo, double hi, const Vec3& mask)
{
    double t = 0.5 * (lo + hi);
    for (int i = 0; i < newtonSteps; ++i) {
        double df = 0.0;
        const double f = slope(c, segment, q, t, mask, &df);
        if (f == 0.0)
            return t;
        (f < 0.0 ? lo : hi) = t;
        double next = t - f / df;
        if (!(df > 0.0) || !(next > lo && next < hi))
            next = 0.5 * (lo + hi);
        if (std::abs(next - t) < 1e-15 || hi - lo < 1e-15)
            return next;
        t = next;
    }
    return t;
}

// Plain Newton from t, kept in [0, 1], for a minimum no sign change brackets.
double polish(const PiecewiseCurve& c, int segment, const Vec3& q, double t, const Vec3& mask)
{
    for (int i = 0; i < 12; ++i) {
        double df = 0.0;
        const double f = slope(c, segment, q, t, mask, &df);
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
        const double step = 1.0 / double(samplesPerSegment - 1);
        double f[samplesPerSegment], d[samplesPerSegment];
        for (int k = 0; k < samplesPerSegment; ++k) {
            const double t = k == samplesPerSegment - 1 ? 1.0 : k * step;
            f[k] = slope(curve, s, query, t, mask, nullptr);
            d[k] = (curve.point(s, t) - query).cwiseProduct(mask).squaredNorm();
        }
        for (int k = 1; k < samplesPerSegment; ++k) {
            const double t = k == samplesPerSegment - 1 ? 1.0 : k * step;
            if (f[k - 1] <= 0.0 && f[k] >= 0.0 && !(f[k - 1] == 0.0 && f[k] == 0.0))
                consider(curve, s, query, refine(curve, s, query, t - step, t, mask), mask, best);
            // a minimum and a maximum between two samples (near a cusp) hide from the signs
            else if (k + 1 < samplesPerSegment && d[k] <= d[k - 1] && d[k] <= d[k + 1])
                consider(curve, s, query, polish(curve, s, query, t, mask), mask, best);
        }
        consider(curve, s, query, 1.0, mask, best);
    }
    return best;
}

}  // namespace curves::engine
