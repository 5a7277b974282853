#include "engine/piecewise_curve.h"

#include "engine/global_spline.h"
#include "engine/hobby.h"
#include "engine/validate.h"

#include <algorithm>
#include <cmath>

namespace curves::engine {

BuildResult PiecewiseCurve::build(const CurveSpec& spec)
{
    return assemble(spec, {});
}

BuildResult PiecewiseCurve::assemble(const CurveSpec& spec, std::vector<CubicBezier> storage, bool keepTangents)
{
    // the global solvers check the points as they go; everything else is validated up front
    const bool checksPoints = spec.kind == CurveKind::Natural || spec.kind == CurveKind::Function;
    if (auto error = checksPoints ? validateShape(spec) : validate(spec))
        return *error;
    PiecewiseCurve curve;
    curve.m_kind = spec.kind;
    curve.m_dimension = spec.dimension;
    curve.m_closed = spec.closed;
    curve.m_segmentCount = segmentCountFor(spec);
    switch (spec.kind) {
    case CurveKind::Polynomial:
        if (auto error = curve.buildPolynomial(spec))
            return *error;
        break;
    case CurveKind::Function:
    case CurveKind::Natural: {
        std::vector<Vec3>* tangents = keepTangents ? &curve.m_window.tangents : nullptr;
        curve.m_bezier = spec.kind == CurveKind::Natural ? naturalSplineSegments(spec, std::move(storage), tangents)
                                                         : functionSplineSegments(spec, std::move(storage), tangents);
        if (curve.m_bezier.empty()) {  // a bad point, or an overflow
            if (auto error = validate(spec))
                return *error;
            return overflowError();
        }
        return curve;
    }
    case CurveKind::Hobby:
        curve.m_bezier = hobbySegments(spec, std::move(storage));
        if (curve.m_bezier.empty())
            return overflowError();
        return curve;
    default:
        curve.m_bezier = std::move(storage);
        curve.m_bezier.resize(static_cast<std::size_t>(curve.m_segmentCount));
        for (int s = 0; s < curve.m_segmentCount; ++s)
            curve.m_bezier[static_cast<std::size_t>(s)] = localSegment(spec, s);
    }
    if (!std::all_of(curve.m_bezier.begin(), curve.m_bezier.end(),
                     [](const CubicBezier& z) { return z.allFinite(); }))
        return overflowError();
    return curve;
}

Rebuilt PiecewiseCurve::rebuild(PiecewiseCurve previous, const CurveSpec& spec, int firstPoint, int lastPoint)
{
    const int n = static_cast<int>(spec.points.size());
    const bool windowed = spec.kind == CurveKind::Natural || spec.kind == CurveKind::Function;
    const bool matches = (isLocalKind(spec.kind) || windowed) && previous.m_kind == spec.kind &&
                         previous.m_closed == spec.closed && previous.m_dimension == spec.dimension &&
                         previous.m_segmentCount > 0 && previous.m_segmentCount == segmentCountFor(spec) &&
                         (spec.kind != CurveKind::Hermite || spec.tangents.size() == spec.points.size());
    auto solveWhole = [&](bool keepTangents = false) {
        Rebuilt whole{assemble(spec, std::move(previous.m_bezier), keepTangents), {}};
        if (const auto* curve = std::get_if<PiecewiseCurve>(&whole.curve))
            whole.resolved = {0, curve->segmentCount()};
        return whole;
    };
    if (!matches)
        return solveWhole();
    firstPoint = std::clamp(firstPoint, 0, n - 1);
    lastPoint = std::clamp(lastPoint, firstPoint, n - 1);
    // every point of a global curve moved (a transform): solve it whole, which checks the points
    // as it goes (a separate pass over them would cost as much again)
    if (windowed && lastPoint - firstPoint + 1 >= n)
        return solveWhole(!previous.m_window.tangents.empty());
    if (auto error = validatePoints(spec, firstPoint, lastPoint))
        return {*error, {}};
    if (windowed) {
        if (auto range = resolveGlobalWindow(spec, previous.m_bezier, firstPoint, lastPoint, previous.m_window))
            return {std::move(previous), *range};
        // no tangents kept yet (the next move is windowed), the window would be the whole curve,
        // or a value overflowed
        return solveWhole(true);
    }
    const SegmentRange range = segmentsShapedBy(spec, firstPoint, lastPoint);
    for (int k = 0; k < range.count; ++k) {
        const int s = (range.first + k) % previous.m_segmentCount;
        const CubicBezier z = localSegment(spec, s);
        if (!z.allFinite())
            return {overflowError(), {}};
        previous.m_bezier[static_cast<std::size_t>(s)] = z;
    }
    return {std::move(previous), range};
}

PiecewiseCurve PiecewiseCurve::preparedForEdits(PiecewiseCurve curve, const CurveSpec& spec)
{
    const bool global = spec.kind == CurveKind::Natural || spec.kind == CurveKind::Function;
    if (!global || curve.m_kind != spec.kind || curve.m_segmentCount == 0 || !curve.m_window.tangents.empty())
        return curve;
    BuildResult prepared = assemble(spec, {}, true);  // the same spec: the same segments
    if (auto* c = std::get_if<PiecewiseCurve>(&prepared))
        return std::move(*c);
    return curve;
}

int PiecewiseCurve::clampSegment(int segment) const noexcept
{
    return std::clamp(segment, 0, std::max(m_segmentCount - 1, 0));
}

std::span<const CubicBezier> PiecewiseCurve::segmentPieces(int segment) const
{
    if (m_segmentCount == 0)
        return {};
    const auto s = static_cast<std::size_t>(clampSegment(segment));
    if (m_pieceStart.empty())
        return {m_bezier.data() + s, 1};
    const auto first = static_cast<std::size_t>(m_pieceStart[s]);
    const auto last = static_cast<std::size_t>(m_pieceStart[s + 1]);
    return {m_bezier.data() + first, last - first};
}

std::optional<std::pair<std::size_t, double>> PiecewiseCurve::locate(int segment, double t) const noexcept
{
    if (m_segmentCount == 0)
        return std::nullopt;
    return std::pair{static_cast<std::size_t>(clampSegment(segment)), std::clamp(t, 0.0, 1.0)};
}

Vec3 PiecewiseCurve::graphOrClampedPoint(int segment, double t0) const
{
    const auto at = locate(segment, t0);
    if (!at)
        return Vec3::Zero();
    const auto [s, t] = *at;
    if (m_kind == CurveKind::Polynomial) {
        const double x = std::lerp(m_knotX[s], m_knotX[s + 1], t);
        return Vec3(x, m_polynomial.value(x), 0.0);
    }
    Vec3 p = m_bezier[s].point(t);
    if (m_kind == CurveKind::Function)
        p.x() = std::lerp(m_bezier[s].p0.x(), m_bezier[s].p3.x(), t);
    return p;
}

Vec3 PiecewiseCurve::derivative(int segment, double t0) const
{
    const auto at = locate(segment, t0);
    if (!at)
        return Vec3::Zero();
    const auto [s, t] = *at;
    if (m_kind == CurveKind::Polynomial) {
        const double h = m_knotX[s + 1] - m_knotX[s];
        return Vec3(h, h * m_polynomial.derivative(std::lerp(m_knotX[s], m_knotX[s + 1], t)), 0.0);
    }
    return m_bezier[s].derivative(t);
}

Vec3 PiecewiseCurve::secondDerivative(int segment, double t0) const
{
    const auto at = locate(segment, t0);
    if (!at)
        return Vec3::Zero();
    const auto [s, t] = *at;
    if (m_kind == CurveKind::Polynomial) {
        const double h = m_knotX[s + 1] - m_knotX[s];
        const double x = std::lerp(m_knotX[s], m_knotX[s + 1], t);
        return Vec3(0.0, h * h * m_polynomial.secondDerivative(x), 0.0);
    }
    return m_bezier[s].secondDerivative(t);
}

Vec3 PiecewiseCurve::thirdDerivative(int segment, double t0) const
{
    const auto at = locate(segment, t0);
    if (!at)
        return Vec3::Zero();
    const auto [s, t] = *at;
    if (m_kind == CurveKind::Polynomial) {
        const double h = m_knotX[s + 1] - m_knotX[s];
        const double x = std::lerp(m_knotX[s], m_knotX[s + 1], t);
        return Vec3(0.0, h * h * h * m_polynomial.thirdDerivative(x), 0.0);
    }
    return m_bezier[s].thirdDerivative();
}

}  // namespace curves::engine
