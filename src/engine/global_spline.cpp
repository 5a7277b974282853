#include "engine/global_spline.h"

#include "engine/knots.h"
#include "engine/tridiagonal.h"

namespace curves::engine {

namespace {

std::vector<Vec3> openTangents(const std::vector<Vec3>& p, const std::vector<double>& h,
                               const EndDerivatives& ends)
{
    const std::size_t n = p.size();
    Tridiagonal a{std::vector<double>(n, 0.0), std::vector<double>(n), std::vector<double>(n, 0.0)};
    std::vector<Vec3> rhs(n);
    Vec3 previousSlope = (p[1] - p[0]) / h[0];  // Δ_{i-1} / h_{i-1}
    if (ends.start) {
        a.diag[0] = 1.0;
        rhs[0] = *ends.start;
    } else {
        a.diag[0] = 2.0;
        a.sup[0] = 1.0;
        rhs[0] = 3.0 * previousSlope;
    }
    for (std::size_t i = 1; i + 1 < n; ++i) {
        const Vec3 slope = (p[i + 1] - p[i]) / h[i];
        a.sub[i] = h[i];
        a.diag[i] = 2.0 * (h[i - 1] + h[i]);
        a.sup[i] = h[i - 1];
        rhs[i] = 3.0 * (h[i] * previousSlope + h[i - 1] * slope);
        previousSlope = slope;
    }
    if (ends.end) {
        a.diag[n - 1] = 1.0;
        rhs[n - 1] = *ends.end;
    } else {
        a.sub[n - 1] = 1.0;
        a.diag[n - 1] = 2.0;
        rhs[n - 1] = 3.0 * previousSlope;
    }
    return solveTridiagonal(a, std::move(rhs));
}

std::vector<Vec3> closedTangents(const std::vector<Vec3>& p, const std::vector<double>& h)
{
    const std::size_t n = p.size();
    Tridiagonal a{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
    std::vector<Vec3> rhs(n);
    Vec3 previousSlope = (p[0] - p[n - 1]) / h[n - 1];
    for (std::size_t i = 0; i < n; ++i) {
        const std::size_t next = i + 1 < n ? i + 1 : 0;
        const double hPrev = i > 0 ? h[i - 1] : h[n - 1];
        const Vec3 slope = (p[next] - p[i]) / h[i];
        a.sub[i] = h[i];  // row 0: the corner A(0, n-1)
        a.diag[i] = 2.0 * (hPrev + h[i]);
        a.sup[i] = hPrev;  // row n-1: the corner A(n-1, 0)
        rhs[i] = 3.0 * (h[i] * previousSlope + hPrev * slope);
        previousSlope = slope;
    }
    return solveCyclicTridiagonal(a, std::move(rhs));
}

std::vector<CubicBezier> hermiteSegments(const std::vector<Vec3>& p, const std::vector<double>& h,
                                         const std::vector<Vec3>& d)
{
    const std::size_t n = p.size();
    std::vector<CubicBezier> segments(h.size());
    for (std::size_t i = 0; i < h.size(); ++i) {
        const std::size_t next = i + 1 < n ? i + 1 : 0;
        const double third = h[i] / 3.0;
        segments[i] = {p[i], p[i] + third * d[i], p[next] - third * d[next], p[next]};
    }
    return segments;
}

std::optional<Vec3> clampedDerivative(const EndCondition& end)
{
    if (end.type == EndCondition::Type::Clamped)
        return end.derivative;
    return std::nullopt;
}

std::optional<Vec3> clampedSlope(const EndCondition& end)
{
    if (end.type == EndCondition::Type::Clamped)
        return Vec3(1.0, end.slope, 0.0);  // d(x, y)/dx
    return std::nullopt;
}

}  // namespace

std::vector<Vec3> splineTangents(const std::vector<Vec3>& points, const std::vector<double>& h,
                                 bool closed, const EndDerivatives& ends)
{
    return closed ? closedTangents(points, h) : openTangents(points, h, ends);
}

std::vector<CubicBezier> naturalSplineSegments(const CurveSpec& spec)
{
    const std::vector<double> h = knotIntervals(spec.points, spec.closed, spec.parameterization);
    const EndDerivatives ends{clampedDerivative(spec.start), clampedDerivative(spec.end)};
    const std::vector<Vec3> d = splineTangents(spec.points, h, spec.closed, ends);
    return hermiteSegments(spec.points, h, d);
}

std::vector<CubicBezier> functionSplineSegments(const CurveSpec& spec)
{
    const std::vector<Vec3>& p = spec.points;
    std::vector<double> h(p.size() - 1);
    for (std::size_t i = 0; i + 1 < p.size(); ++i)
        h[i] = p[i + 1].x() - p[i].x();
    const EndDerivatives ends{clampedSlope(spec.start), clampedSlope(spec.end)};
    const std::vector<Vec3> d = splineTangents(p, h, false, ends);
    std::vector<CubicBezier> segments = hermiteSegments(p, h, d);
    for (std::size_t i = 0; i < segments.size(); ++i) {
        segments[i].c1.x() = p[i].x() + h[i] / 3.0;
        segments[i].c2.x() = p[i + 1].x() - h[i] / 3.0;
    }
    return segments;
}

}  // namespace curves::engine
