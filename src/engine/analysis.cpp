#include "engine/analysis.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace curves::engine {

namespace {

// 8-point Gauss-Legendre on [-1, 1]: symmetric nodes and their weights.
constexpr double glNodes[4] = {0.18343464249564978, 0.525532409916329, 0.7966664774136267,
                               0.9602898564975362};
constexpr double glWeights[4] = {0.36268378337836177, 0.31370664587788705, 0.22238103445337434,
                                 0.10122853629037669};
constexpr double arcTolerance = 1e-12;
constexpr int maxArcDepth = 40;

double speedIntegral(const PiecewiseCurve& c, int segment, double a, double b)
{
    const double mid = 0.5 * (a + b), half = 0.5 * (b - a);
    double sum = 0.0;
    for (int k = 0; k < 4; ++k) {
        const double dt = half * glNodes[k];
        sum += glWeights[k] * (c.derivative(segment, mid - dt).norm() + c.derivative(segment, mid + dt).norm());
    }
    return half * sum;
}

double adaptiveLength(const PiecewiseCurve& c, int segment, double a, double b, double whole, int depth)
{
    const double mid = 0.5 * (a + b);
    const double left = speedIntegral(c, segment, a, mid), right = speedIntegral(c, segment, mid, b);
    const double both = left + right;
    if (depth >= maxArcDepth || std::abs(both - whole) <= arcTolerance * both)
        return both;
    return adaptiveLength(c, segment, a, mid, left, depth + 1) +
           adaptiveLength(c, segment, mid, b, right, depth + 1);
}

}  // namespace

double curvature(const PiecewiseCurve& curve, int segment, double t)
{
    const Vec3 d1 = curve.derivative(segment, t), d2 = curve.secondDerivative(segment, t);
    const double speed = d1.norm();
    if (!(speed > 0.0))
        return 0.0;
    const double numerator = curve.dimension() == 2 ? d1.x() * d2.y() - d1.y() * d2.x() : d1.cross(d2).norm();
    const double k = numerator / (speed * speed * speed);
    return std::isfinite(k) ? k : 0.0;
}

double torsion(const PiecewiseCurve& curve, int segment, double t)
{
    const Vec3 b = curve.derivative(segment, t).cross(curve.secondDerivative(segment, t));
    const double b2 = b.squaredNorm();
    if (!(b2 > 0.0))
        return 0.0;
    const double tau = b.dot(curve.thirdDerivative(segment, t)) / b2;
    return std::isfinite(tau) ? tau : 0.0;
}

Vec3 principalNormal(const PiecewiseCurve& curve, int segment, double t)
{
    const Vec3 d1 = curve.derivative(segment, t);
    const Vec3 n = d1.cross(curve.secondDerivative(segment, t)).cross(d1);
    const double length = n.norm();
    if (!(length > 0.0) || !std::isfinite(length))
        return Vec3::Zero();
    return n / length;
}

CurvatureExtremes curvatureExtremes(const PiecewiseCurve& curve, int segment, int samples)
{
    CurvatureExtremes e;
    const int n = std::max(2, samples);
    double kappa[maxExtremeSamples], tau[maxExtremeSamples];
    const int count = std::min(n, maxExtremeSamples);
    for (int j = 0; j < count; ++j) {
        const double t = double(j) / double(count - 1);
        kappa[j] = std::abs(curvature(curve, segment, t));
        tau[j] = std::abs(torsion(curve, segment, t));
        if (kappa[j] > e.maxCurvature) {
            e.maxCurvature = kappa[j];
            e.maxCurvatureAt = t;
        }
    }
    // torsion grows without bound where the curve straightens (P' x P'' -> 0): it counts only
    // where the segment bends, at least torsionCurvatureFloor of its largest curvature
    for (int j = 0; j < count; ++j)
        if (kappa[j] >= torsionCurvatureFloor * e.maxCurvature)
            e.maxTorsion = std::max(e.maxTorsion, tau[j]);
    return e;
}

double curvaturePeak(const PiecewiseCurve& curve, int segment, double lo, double hi, int sign)
{
    const auto f = [&](double t) {
        const double k = curvature(curve, segment, t);
        return sign == 0 ? std::abs(k) : sign * k;
    };
    lo = std::clamp(lo, 0.0, 1.0);
    hi = std::clamp(hi, lo, 1.0);
    const double g = 0.5 * (std::sqrt(5.0) - 1.0);
    double a = lo, b = hi, c = b - g * (b - a), d = a + g * (b - a);
    double fc = f(c), fd = f(d);
    for (int i = 0; i < 64 && b - a > 1e-12; ++i) {
        if (fc > fd) {
            b = d, d = c, fd = fc;
            c = b - g * (b - a), fc = f(c);
        } else {
            a = c, c = d, fc = fd;
            d = a + g * (b - a), fd = f(d);
        }
    }
    double best = 0.5 * (a + b), value = f(best);
    for (double t : {lo, hi})  // a peak at a joint, where the bracket ends (exactly there, on a tie)
        if (const double v = f(t); v >= value) {
            best = t;
            value = v;
        }
    return best;
}

CurvatureExtremes curvatureExtremes(const PiecewiseCurve& curve, int samplesPerSegment)
{
    CurvatureExtremes e;
    for (int s = 0; s < curve.segmentCount(); ++s) {
        const CurvatureExtremes one = curvatureExtremes(curve, s, samplesPerSegment);
        e.maxCurvature = std::max(e.maxCurvature, one.maxCurvature);
        e.maxTorsion = std::max(e.maxTorsion, one.maxTorsion);
    }
    return e;
}

double arcLength(const PiecewiseCurve& curve, int segment)
{
    if (curve.segmentCount() == 0)
        return 0.0;
    const double whole = speedIntegral(curve, segment, 0.0, 1.0);
    if (!(whole > 0.0))
        return 0.0;
    return adaptiveLength(curve, segment, 0.0, 1.0, whole, 0);
}

double arcLength(const PiecewiseCurve& curve, int segmentA, double tA, int segmentB, double tB)
{
    const int n = curve.segmentCount();
    if (n == 0)
        return 0.0;
    segmentA = std::clamp(segmentA, 0, n - 1);
    segmentB = std::clamp(segmentB, 0, n - 1);
    tA = std::clamp(tA, 0.0, 1.0);
    tB = std::clamp(tB, 0.0, 1.0);
    if (segmentB < segmentA || (segmentB == segmentA && tB < tA)) {
        std::swap(segmentA, segmentB);
        std::swap(tA, tB);
    }
    const auto part = [&curve](int segment, double from, double to) {
        const double whole = speedIntegral(curve, segment, from, to);
        return whole > 0.0 ? adaptiveLength(curve, segment, from, to, whole, 0) : 0.0;
    };
    if (segmentA == segmentB)
        return part(segmentA, tA, tB);
    double total = part(segmentA, tA, 1.0) + part(segmentB, 0.0, tB);
    for (int s = segmentA + 1; s < segmentB; ++s)
        total += arcLength(curve, s);
    return total;
}

double arcLength(const PiecewiseCurve& curve)
{
    double total = 0.0;
    for (int s = 0; s < curve.segmentCount(); ++s)
        total += arcLength(curve, s);
    return total;
}

}  // namespace curves::engine
