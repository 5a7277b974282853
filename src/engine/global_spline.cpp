#include "engine/global_spline.h"

#include "engine/knots.h"
#include "engine/tridiagonal.h"

#include <optional>

namespace curves::engine {

namespace {

// The solver's workspace inside the output: while solving, segment slot i keeps x_i in p0, the
// eliminated super-diagonal in c2.x, the cyclic z_i in c2.y and the knot interval h_i in c2.z.
// An open curve has one row more than segments; that row lives here.
class SegmentWorkspace {
public:
    explicit SegmentWorkspace(std::vector<CubicBezier>& segments) : m_s(segments.data()), m_size(segments.size()) {}
    Vec3& x(std::size_t i) { return i < m_size ? m_s[i].p0 : m_lastX; }
    double& upper(std::size_t i) { return i < m_size ? m_s[i].c2.x() : m_lastUpper; }
    double& z(std::size_t i) { return i < m_size ? m_s[i].c2.y() : m_lastZ; }
    double& h(std::size_t i) { return m_s[i].c2.z(); }

private:
    CubicBezier* m_s;  // size() of a 96-byte element costs a multiply per call: keep it
    std::size_t m_size;
    Vec3 m_lastX = Vec3::Zero();
    double m_lastUpper = 0.0, m_lastZ = 0.0;
};

// The workspace of a solve that keeps only the tangents: x(i) is the output, the eliminated
// super-diagonal and the cyclic z_i are scratch (freed on return), and of the knot intervals only
// the last and the latest two are ever read again by the rows.
class TangentWorkspace {
public:
    TangentWorkspace(std::vector<Vec3>& tangents, std::size_t n, bool closed)
        : m_x(tangents.data()), m_upper(n), m_z(closed ? n : 0), m_last(n - 1)
    {
    }
    Vec3& x(std::size_t i) { return m_x[i]; }
    double& upper(std::size_t i) { return m_upper[i]; }
    double& z(std::size_t i) { return m_z[i]; }
    double& h(std::size_t i) { return i == m_last ? m_lastH : m_h[i & 1]; }

private:
    Vec3* m_x;
    std::vector<double> m_upper, m_z;
    std::size_t m_last;
    double m_lastH = 0.0;
    double m_h[2] = {0.0, 0.0};
};

struct Ends {
    std::optional<Vec3> start, end;  // clamped derivatives; empty: natural (P'' = 0)
};

// Rows of the tangent system in order; each knot interval and slope Δ_i / h_i is computed once.
template <typename Knot, typename Work>
class TangentRows {
public:
    TangentRows(const CurveSpec& spec, const Ends& ends, Work& work, Knot knot)
        : m_p(spec.points), m_n(spec.points.size()), m_closed(spec.closed), m_dimension(spec.dimension), m_ends(ends),
          m_work(work), m_knot(knot)
    {
        if (m_closed) {
            m_work.h(m_n - 1) = m_knot(m_p[m_n - 1], m_p[0]);
            m_previousSlope = (m_p[0] - m_p[m_n - 1]) * (1.0 / m_work.h(m_n - 1));
            m_valid = m_work.h(m_n - 1) > 0.0;
        }
        m_valid = m_valid && (spec.dimension == 3 || m_p[0].z() == 0.0);
    }

    // Every knot interval was positive and every 2-D point had z = 0 (non-finite values show
    // up as NaN in the solution instead).
    [[nodiscard]] bool valid() const noexcept { return m_valid; }

    TridiagonalRow operator()(std::size_t i)
    {
        if (!m_closed && i + 1 == m_n) {
            if (m_ends.end)
                return {0.0, 1.0, 0.0, *m_ends.end};
            return {1.0, 2.0, 0.0, 3.0 * m_previousSlope};
        }
        const std::size_t next = i + 1 < m_n ? i + 1 : 0;
        const double h = m_work.h(i) = i + 1 < m_n ? m_knot(m_p[i], m_p[next]) : m_work.h(i);
        m_valid = m_valid && h > 0.0 && (m_dimension == 3 || m_p[next].z() == 0.0);
        const Vec3 slope = (m_p[next] - m_p[i]) * (1.0 / h);
        if (!m_closed && i == 0) {
            m_previousSlope = slope;
            if (m_ends.start)
                return {0.0, 1.0, 0.0, *m_ends.start};
            return {0.0, 2.0, 1.0, 3.0 * slope};
        }
        const double hPrev = m_work.h(i > 0 ? i - 1 : m_n - 1);
        const TridiagonalRow row{h, 2.0 * (hPrev + h), hPrev, 3.0 * (h * m_previousSlope + hPrev * slope)};
        m_previousSlope = slope;
        return row;
    }

private:
    const std::vector<Vec3>& m_p;
    std::size_t m_n;
    bool m_closed;
    int m_dimension;
    bool m_valid = true;
    const Ends& m_ends;
    Work& m_work;
    Knot m_knot;
    Vec3 m_previousSlope = Vec3::Zero();
};

// Solves the tangent system into `work` and says whether every knot interval was positive; the
// tangent of point i is then tangent(spec, work, f, i).
template <typename Knot, typename Work>
bool solveIn(const CurveSpec& spec, const Ends& ends, Work& work, Knot knot, Vec3& f)
{
    const std::size_t n = spec.points.size();
    TangentRows<Knot, Work> rows(spec, ends, work, knot);
    f = Vec3::Zero();
    if (spec.closed)
        f = solveCyclicTridiagonalIn(n, rows, work);
    else
        solveTridiagonalIn(n, rows, work);
    return rows.valid();
}

template <typename Work>
Vec3 tangent(const CurveSpec& spec, Work& work, const Vec3& f, std::size_t i)
{
    return spec.closed ? Vec3(work.x(i) - work.z(i) * f) : work.x(i);
}

// Segment i, points i and next with their tangents and knot interval h.
CubicBezier hermiteSegment(const std::vector<Vec3>& p, std::size_t i, std::size_t next, const Vec3& d, const Vec3& dNext, double h)
{
    const double third = h * (1.0 / 3.0);
    return {p[i], p[i] + third * d, p[next] - third * dNext, p[next]};
}

// Solves for the tangents inside `segments` and turns each slot into its Hermite piece; false if
// a knot interval was not positive or the solution is not finite (0 * x is 0 for every finite x,
// NaN otherwise: one probe, no branches), which is how bad points surface here.
template <typename Knot>
bool solveInto(const CurveSpec& spec, const Ends& ends, std::vector<CubicBezier>& segments, Knot knot, std::vector<Vec3>* tangents)
{
    const std::vector<Vec3>& p = spec.points;
    const std::size_t n = p.size();
    segments.resize(spec.closed ? n : n - 1);
    SegmentWorkspace work(segments);
    Vec3 f;
    const bool valid = solveIn(spec, ends, work, knot, f);
    const Vec3 firstTangent = tangent(spec, work, f, 0);  // slot 0 is overwritten before a closed curve's last segment
    if (tangents) {
        tangents->resize(n);
        for (std::size_t i = 0; i < n; ++i)
            (*tangents)[i] = tangent(spec, work, f, i);
    }
    Vec3 d = firstTangent;
    double probe = 0.0;
    for (std::size_t i = 0; i < segments.size(); ++i) {
        const std::size_t next = i + 1 < n ? i + 1 : 0;
        const Vec3 dNext = next == 0 ? firstTangent : tangent(spec, work, f, next);
        segments[i] = hermiteSegment(p, i, next, d, dNext, work.h(i));
        probe += 0.0 * (segments[i].c1.sum() + segments[i].c2.sum());
        d = dNext;
    }
    return probe == 0.0 && valid;
}

// The tangents alone, in their own vector; empty if a knot interval was not positive or the
// solution is not finite.
template <typename Knot>
std::vector<Vec3> solveTangents(const CurveSpec& spec, const Ends& ends, Knot knot)
{
    const std::size_t n = spec.points.size();
    std::vector<Vec3> tangents(n);
    bool valid = false;
    {
        TangentWorkspace work(tangents, n, spec.closed);
        Vec3 f;
        valid = solveIn(spec, ends, work, knot, f);
        double probe = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
            tangents[i] = tangent(spec, work, f, i);
            probe += 0.0 * tangents[i].sum();
        }
        valid = valid && probe == 0.0;
    }
    if (!valid)
        tangents.clear();
    return tangents;
}

Ends clampedDerivatives(const CurveSpec& spec)
{
    Ends ends;
    if (spec.start.type == EndCondition::Type::Clamped)
        ends.start = spec.start.derivative;
    if (spec.end.type == EndCondition::Type::Clamped)
        ends.end = spec.end.derivative;
    return ends;
}

Ends clampedSlopes(const CurveSpec& spec)
{
    Ends ends;  // d(x, y)/dx
    if (spec.start.type == EndCondition::Type::Clamped)
        ends.start = Vec3(1.0, spec.start.slope, 0.0);
    if (spec.end.type == EndCondition::Type::Clamped)
        ends.end = Vec3(1.0, spec.end.slope, 0.0);
    return ends;
}

auto naturalKnot(Parameterization param)
{
    return [param](const Vec3& a, const Vec3& b) { return knotInterval(a, b, param); };
}

double functionKnot(const Vec3& a, const Vec3& b)
{
    return b.x() - a.x();
}

// A graph's x is linear in t: its segment's x controls sit exactly at the thirds of the interval.
void placeXAtThirds(CubicBezier& z, const Vec3& from, const Vec3& to)
{
    const double h = to.x() - from.x();
    z.c1.x() = from.x() + h / 3.0;
    z.c2.x() = to.x() - h / 3.0;
}

}  // namespace

std::vector<CubicBezier> naturalSplineSegments(const CurveSpec& spec, std::vector<CubicBezier> storage, std::vector<Vec3>* tangents)
{
    if (!solveInto(spec, clampedDerivatives(spec), storage, naturalKnot(spec.parameterization), tangents))
        storage.clear();
    return storage;
}

std::vector<CubicBezier> functionSplineSegments(const CurveSpec& spec, std::vector<CubicBezier> storage, std::vector<Vec3>* tangents)
{
    if (!solveInto(spec, clampedSlopes(spec), storage, functionKnot, tangents))
        storage.clear();
    const std::vector<Vec3>& p = spec.points;
    for (std::size_t i = 0; i < storage.size(); ++i)
        placeXAtThirds(storage[i], p[i], p[i + 1]);
    return storage;
}

std::vector<Vec3> globalSplineTangents(const CurveSpec& spec)
{
    if (spec.kind == CurveKind::Function)
        return solveTangents(spec, clampedSlopes(spec), functionKnot);
    return solveTangents(spec, clampedDerivatives(spec), naturalKnot(spec.parameterization));
}

CubicBezier globalSplineSegment(const CurveSpec& spec, std::span<const Vec3> tangents, std::size_t i)
{
    const std::vector<Vec3>& p = spec.points;
    const std::size_t next = i + 1 < p.size() ? i + 1 : 0;
    if (spec.kind == CurveKind::Function) {
        CubicBezier z = hermiteSegment(p, i, next, tangents[i], tangents[next], functionKnot(p[i], p[next]));
        placeXAtThirds(z, p[i], p[next]);
        return z;
    }
    return hermiteSegment(p, i, next, tangents[i], tangents[next], knotInterval(p[i], p[next], spec.parameterization));
}

}  // namespace curves::engine
