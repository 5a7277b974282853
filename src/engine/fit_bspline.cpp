#include "engine/fit.h"

#include "engine/bezier.h"
#include "engine/bspline.h"
#include "engine/fit_points.h"

#include <Eigen/SparseCholesky>
#include <Eigen/SparseCore>

#include <algorithm>
#include <cmath>

namespace curves::engine {

namespace {

using fit_detail::at;
using fit_detail::distinct;
using fit_detail::extentOf;

// --- B-spline (least squares) ---

// The four cubic B-spline basis values at local parameter t of a uniform span.
void uniformBasis(double t, double (&b)[4])
{
    const double s = 1.0 - t, t2 = t * t, t3 = t2 * t;
    b[0] = s * s * s / 6.0;
    b[1] = (3 * t3 - 6 * t2 + 4) / 6.0;
    b[2] = (-3 * t3 + 3 * t2 + 3 * t + 1) / 6.0;
    b[3] = t3 / 6.0;
}

// The four nonzero basis values of the clamped uniform knot vector 0,0,0,0,1,...,S,S,S,S at u, and
// the first control point they weight (Cox-de Boor).
int clampedBasis(double u, int spans, double (&b)[4])
{
    const int k = std::clamp(int(std::floor(u)), 0, spans - 1);
    const auto knot = [spans](int i) { return double(std::clamp(i - 3, 0, spans)); };  // knots[i]
    const int span = k + 3;  // knots[span] <= u < knots[span + 1]
    double left[4], right[4];
    b[0] = 1.0;
    for (int j = 1; j <= 3; ++j) {
        left[j] = u - knot(span + 1 - j);
        right[j] = knot(span + j) - u;
        double saved = 0.0;
        for (int r = 0; r < j; ++r) {
            const double denominator = right[r + 1] + left[j - r];
            const double temp = denominator != 0 ? b[r] / denominator : 0.0;
            b[r] = saved + right[r + 1] * temp;
            saved = left[j - r] * temp;
        }
        b[j] = saved;
    }
    return k;
}

class BSplineFitter {
public:
    BSplineFitter(const std::vector<Vec3>& points, bool closed) : m_p(points), m_closed(closed)
    {
        m_chord.assign(points.size() + (closed ? 1 : 0), 0.0);
        for (std::size_t i = 1; i < m_chord.size(); ++i)
            m_chord[i] = m_chord[i - 1] + (points[i % points.size()] - points[i - 1]).norm();
    }

    // The curve of `count` control points nearest the points, and its largest deviation.
    std::pair<CurveSpec, double> fit(int count, int rounds)
    {
        CurveSpec spec;
        spec.kind = CurveKind::BSpline;
        spec.closed = m_closed;
        spec.dimension = std::any_of(m_p.begin(), m_p.end(), [](const Vec3& p) { return p.z() != 0.0; }) ? 3 : 2;
        const int spans = m_closed ? count : count - 3;
        std::vector<double> u(m_p.size());
        for (std::size_t i = 0; i < m_p.size(); ++i)
            u[i] = m_chord[i] / m_chord.back() * spans;
        double deviation = INFINITY;
        for (int round = 0; round < rounds; ++round) {
            spec.points = solve(u, count, spans);
            deviation = correct(spec, u, spans);
        }
        return {spec, deviation};
    }

private:
    // Rows of the basis: (first control point, four weights) per point.
    void row(double u, int spans, int count, int& first, double (&b)[4]) const
    {
        if (m_closed) {
            const int k = std::clamp(int(std::floor(u)), 0, spans - 1);
            uniformBasis(u - k, b);
            first = k % count;
        } else {
            first = clampedBasis(u, spans, b);
        }
    }

    std::vector<Vec3> solve(const std::vector<double>& u, int count, int spans) const
    {
        // the normal equations N^T N P = N^T D, gathered by band (each row couples 4 neighbours)
        std::vector<double> band(at(count) * 7, 0.0);  // band[7 a + 3 + d]: row a, column a + d (cyclic)
        Eigen::MatrixXd rhs = Eigen::MatrixXd::Zero(count, 3);
        for (std::size_t i = 0; i < m_p.size(); ++i) {
            int first = 0;
            double b[4];
            row(u[i], spans, count, first, b);
            for (int r = 0; r < 4; ++r) {
                const int a = (first + r) % count;
                rhs.row(a) += b[r] * m_p[i].transpose();
                for (int c = 0; c < 4; ++c)
                    band[at(7 * a + 3 + c - r)] += b[r] * b[c];
            }
        }
        std::vector<Eigen::Triplet<double>> normal;
        normal.reserve(at(count) * 7 + 2);
        for (int a = 0; a < count; ++a)
            for (int d = -3; d <= 3; ++d)
                if (const double v = band[at(7 * a + 3 + d)]; v != 0.0)
                    normal.emplace_back(a, ((a + d) % count + count) % count, v);
        if (!m_closed) {  // the ends pass through the first and last points: P0 and Pn-1 fixed
            const double big = 1e9 * double(m_p.size());
            normal.emplace_back(0, 0, big);
            normal.emplace_back(count - 1, count - 1, big);
            rhs.row(0) += big * m_p.front().transpose();
            rhs.row(count - 1) += big * m_p.back().transpose();
        }
        for (int i = 0; i < count; ++i)
            normal.emplace_back(i, i, 1e-12);  // a span with no points still has an answer
        Eigen::SparseMatrix<double> A(count, count);
        A.setFromTriplets(normal.begin(), normal.end());
        Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt(A);
        const Eigen::MatrixXd x = ldlt.solve(rhs);
        std::vector<Vec3> out(at(count));
        for (int i = 0; i < count; ++i)
            out[at(i)] = x.row(i).transpose();
        return out;
    }

    // Each parameter moved to its point's nearest place on its span's piece (Newton, two steps),
    // and the largest distance left.
    double correct(const CurveSpec& spec, std::vector<double>& u, int spans) const
    {
        std::vector<CubicBezier> pieces(at(spans));
        for (int s = 0; s < spans; ++s)
            pieces[at(s)] = bsplineSegment(spec, s);
        double worst = 0;
        for (std::size_t i = 0; i < m_p.size(); ++i) {
            double v = u[i];
            for (int step = 0; step < 2; ++step) {
                const int k = std::clamp(int(std::floor(v)), 0, spans - 1);
                const CubicBezier& z = pieces[at(k)];
                const double t = v - k;
                const Vec3 q = z.point(t) - m_p[i];
                const Vec3 d1 = z.derivative(t), d2 = z.secondDerivative(t);
                const double denominator = d1.dot(d1) + q.dot(d2);
                if (denominator > 0)
                    v = std::clamp(v - q.dot(d1) / denominator, 0.0, double(spans));
            }
            if (!m_closed && (i == 0 || i + 1 == m_p.size()))
                v = i == 0 ? 0.0 : double(spans);
            u[i] = v;
            const int k = std::clamp(int(std::floor(v)), 0, spans - 1);
            worst = std::max(worst, (pieces[at(k)].point(v - k) - m_p[i]).norm());
        }
        return worst;
    }

    const std::vector<Vec3>& m_p;
    bool m_closed;
    std::vector<double> m_chord;
};

}  // namespace

FitResult fitBSpline(const std::vector<Vec3>& input, const FitOptions& options)
{
    FitResult result;
    const std::vector<Vec3> p = distinct(input, options.closed);
    const int n = int(p.size());
    const int fewest = options.closed ? 3 : 4;
    if (n < fewest)
        return result;
    const double tolerance = std::max(options.tolerance, 1e-12 * extentOf(p));
    // the count is searched on at most 20,000 of the points (every k-th, the ends kept), then
    // checked, and grown if need be, on all of them
    const int stride = std::max(1, n / 20000);
    std::vector<Vec3> subset;
    for (int i = 0; i < n; i += stride)
        subset.push_back(p[at(i)]);
    if (!options.closed && subset.back() != p.back())
        subset.push_back(p.back());
    BSplineFitter coarse(subset, options.closed);
    const int most = int(subset.size());
    int low = fewest - 1, high = fewest;
    while (coarse.fit(high, 1).second > tolerance && high < most) {
        low = high;
        high = std::min(most, high * 2);
    }
    while (high - low > 1) {
        const int middle = (low + high) / 2;
        (coarse.fit(middle, 1).second <= tolerance ? high : low) = middle;
    }
    BSplineFitter full(p, options.closed);
    auto best = full.fit(high, 3);
    while (best.second > tolerance && high < n) {
        high = std::min(n, std::max(high + 1, high + high / 10));
        best = full.fit(high, 3);
    }
    result.spec = std::move(best.first);
    result.maxDeviation = best.second;
    return result;
}

}  // namespace curves::engine
