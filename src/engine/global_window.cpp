#include "engine/global_window.h"

#include "engine/knots.h"
#include "engine/tridiagonal.h"

#include <algorithm>
#include <cmath>

namespace curves::engine {

namespace {

// The rows of the tangent system in any order, as global_spline.cpp's solver builds them in turn
// (the same arithmetic, so an unchanged row is the same row to the bit).
class GlobalRows {
public:
    explicit GlobalRows(const CurveSpec& spec)
        : m_p(spec.points), m_n(static_cast<int>(spec.points.size())), m_closed(spec.closed),
          m_function(spec.kind == CurveKind::Function), m_parameterization(spec.parameterization)
    {
        auto end = [&](const EndCondition& e) -> std::optional<Vec3> {
            if (m_closed || e.type != EndCondition::Type::Clamped)
                return std::nullopt;
            return m_function ? Vec3(1.0, e.slope, 0.0) : e.derivative;
        };
        m_start = end(spec.start);
        m_end = end(spec.end);
    }

    [[nodiscard]] int count() const noexcept { return m_n; }
    [[nodiscard]] bool closed() const noexcept { return m_closed; }
    [[nodiscard]] bool function() const noexcept { return m_function; }
    [[nodiscard]] int wrap(int i) const noexcept { return m_closed ? ((i % m_n) + m_n) % m_n : i; }
    [[nodiscard]] const Vec3& point(int i) const { return m_p[static_cast<std::size_t>(wrap(i))]; }

    [[nodiscard]] double interval(const Vec3& a, const Vec3& b) const
    {
        return m_function ? b.x() - a.x() : knotInterval(a, b, m_parameterization);
    }
    [[nodiscard]] double interval(int i) const { return interval(point(i), point(i + 1)); }

    [[nodiscard]] TridiagonalRow row(int i) const
    {
        if (!m_closed && i == m_n - 1) {
            if (m_end)
                return {0.0, 1.0, 0.0, *m_end};
            const Vec3 slope = (point(i) - point(i - 1)) * (1.0 / interval(i - 1));
            return {1.0, 2.0, 0.0, 3.0 * slope};
        }
        const double h = interval(i);
        const Vec3 slope = (point(i + 1) - point(i)) * (1.0 / h);
        if (!m_closed && i == 0) {
            if (m_start)
                return {0.0, 1.0, 0.0, *m_start};
            return {0.0, 2.0, 1.0, 3.0 * slope};
        }
        const double hPrev = interval(i - 1);
        const Vec3 previousSlope = (point(i) - point(i - 1)) * (1.0 / hPrev);
        return {h, 2.0 * (hPrev + h), hPrev, 3.0 * (h * previousSlope + hPrev * slope)};
    }

private:
    const std::vector<Vec3>& m_p;
    int m_n;
    bool m_closed, m_function;
    Parameterization m_parameterization;
    std::optional<Vec3> m_start, m_end;
};

void include(GlobalWindowState& state, const Vec3& p)
{
    state.low = state.low.cwiseMin(p);
    state.high = state.high.cwiseMax(p);
}

void measure(const GlobalRows& rows, GlobalWindowState& state)
{
    state.low = state.high = rows.point(0);
    state.maxInterval = 0.0;
    const int intervals = rows.closed() ? rows.count() : rows.count() - 1;
    for (int i = 0; i < rows.count(); ++i) {
        include(state, rows.point(i));
        if (i < intervals)
            state.maxInterval = std::max(state.maxInterval, rows.interval(i));
    }
    state.measured = true;
}

bool isFinite(const CubicBezier& z)
{
    return z.p0.allFinite() && z.c1.allFinite() && z.c2.allFinite() && z.p3.allFinite();
}

}  // namespace

std::optional<SegmentRange> resolveGlobalWindow(const CurveSpec& spec, std::vector<CubicBezier>& segments, int first, int last,
                                                GlobalWindowState& state)
{
    const GlobalRows rows(spec);
    const int n = rows.count();
    const int segmentCount = spec.closed ? n : n - 1;
    if (n < 2 || int(segments.size()) != segmentCount || int(state.tangents.size()) != n || first > last)
        return std::nullopt;
    auto previousTangent = [&](int i) { return state.tangents[static_cast<std::size_t>(rows.wrap(i))]; };
    // the rows the move changed: those that read a moved point
    int lo = first - 1, hi = last + 1;
    if (!spec.closed) {
        lo = std::max(lo, 0);
        hi = std::min(hi, n - 1);
    } else if (hi - lo + 1 >= n) {
        return std::nullopt;
    }
    if (!state.measured)
        measure(rows, state);
    for (int i = first; i <= last; ++i)
        include(state, rows.point(i));
    for (int i = first - 1; i <= last; ++i)  // the intervals a moved point bounds
        if (spec.closed || (i >= 0 && i < segmentCount))
            state.maxInterval = std::max(state.maxInterval, rows.interval(i));

    // how far the old tangents are from solving the new rows
    double reach = 0.0;  // S of the header
    for (int i = lo; i <= hi; ++i) {
        const TridiagonalRow r = rows.row(rows.wrap(i));
        Vec3 residual = r.rhs - r.diag * previousTangent(i);
        if (spec.closed || i > 0)
            residual -= r.sub * previousTangent(i - 1);
        if (spec.closed || i < n - 1)
            residual -= r.sup * previousTangent(i + 1);
        reach += residual.cwiseAbs().maxCoeff() / std::abs(r.diag);
    }
    const double tolerance = windowRelativeTolerance * (state.high - state.low).norm();
    const double worst = 3.0 * state.maxInterval * reach;  // the error bound's factor of 2^-K
    if (!std::isfinite(worst) || !(tolerance > 0.0))
        return std::nullopt;
    const double k = worst <= tolerance ? 1.0 : std::ceil(std::log2(worst / tolerance));
    if (k > double(n))
        return std::nullopt;
    int left = lo - int(k), right = hi + int(k);  // the rows solved again
    if (!spec.closed) {
        left = std::max(left, 0);
        right = std::min(right, n - 1);
    } else if (right - left + 1 > n - 2) {
        return std::nullopt;  // the window would meet itself round the curve
    }
    if (2 * (right - left + 1) > n)
        return std::nullopt;  // most of the curve: the whole solve is as quick, and streams
    const bool fixedLeft = spec.closed || left > 0, fixedRight = spec.closed || right < n - 1;
    const Vec3 leftTangent = fixedLeft ? previousTangent(left - 1) : Vec3::Zero();
    const Vec3 rightTangent = fixedRight ? previousTangent(right + 1) : Vec3::Zero();

    const int size = right - left + 1;
    VectorWorkspace work(static_cast<std::size_t>(size));
    auto windowRow = [&](std::size_t row) {
        TridiagonalRow r = rows.row(rows.wrap(left + int(row)));
        if (row == 0 && fixedLeft) {
            r.rhs -= r.sub * leftTangent;
            r.sub = 0.0;
        }
        if (int(row) == size - 1 && fixedRight) {
            r.rhs -= r.sup * rightTangent;
            r.sup = 0.0;
        }
        return r;
    };
    solveTridiagonalIn(static_cast<std::size_t>(size), windowRow, work);

    auto tangent = [&](int i) -> Vec3 {
        if (i < left)
            return leftTangent;
        if (i > right)
            return rightTangent;
        Vec3 d = work.x(static_cast<std::size_t>(i - left));
        if (rows.function())
            d.x() = 1.0;
        return d;
    };
    const int firstSegment = spec.closed ? left - 1 : std::max(left - 1, 0);
    const int lastSegment = spec.closed ? right : std::min(right, n - 2);
    for (int i = firstSegment; i <= lastSegment; ++i) {
        const Vec3& p = rows.point(i);
        const Vec3& q = rows.point(i + 1);
        const double h = rows.interval(i);
        const double third = h * (1.0 / 3.0);
        CubicBezier z{p, p + third * tangent(i), q - third * tangent(i + 1), q};
        if (rows.function()) {  // x is linear in t: controls at the thirds
            z.c1.x() = p.x() + h / 3.0;
            z.c2.x() = q.x() - h / 3.0;
        }
        if (!isFinite(z))
            return std::nullopt;
        segments[static_cast<std::size_t>(rows.wrap(i))] = z;
    }
    for (int i = left; i <= right; ++i)
        state.tangents[static_cast<std::size_t>(rows.wrap(i))] = tangent(i);
    return SegmentRange{rows.wrap(firstSegment), lastSegment - firstSegment + 1};
}

}  // namespace curves::engine
