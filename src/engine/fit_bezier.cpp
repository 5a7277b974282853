#include "engine/fit.h"

#include "engine/bezier.h"
#include "engine/fit_points.h"

#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace curves::engine {

namespace {

using fit_detail::at;
using fit_detail::distinct;
using fit_detail::extentOf;

// Neighbours at least a window's distance away along the sequence (cyclic when closed): the
// directions they give are steadier than the noise between adjacent points.
class Windowed {
public:
    Windowed(const std::vector<Vec3>& p, bool cyclic, double window) : m_p(p), m_cyclic(cyclic), m_window(window) {}

    [[nodiscard]] int size() const { return int(m_p.size()); }
    [[nodiscard]] const Vec3& point(int i) const { return m_p[at(wrap(i))]; }
    [[nodiscard]] int wrap(int i) const
    {
        const int n = size();
        return m_cyclic ? ((i % n) + n) % n : std::clamp(i, 0, n - 1);
    }
    // The nearest index before (step -1) or after (+1) i whose point is a window away, within `limit` steps.
    [[nodiscard]] int reach(int i, int step, int limit) const
    {
        int j = i;
        for (int k = 0; k < std::min(limit, size() - 1); ++k) {
            const int next = j + step;
            if (!m_cyclic && (next < 0 || next >= size()))
                break;
            j = next;
            if ((point(j) - point(i)).norm() >= m_window)
                break;
        }
        return wrap(j);
    }
    // The direction of travel through i.
    [[nodiscard]] Vec3 through(int i, int limit) const
    {
        const Vec3 d = point(reach(i, 1, limit)) - point(reach(i, -1, limit));
        return d.norm() > 0 ? Vec3(d.normalized()) : Vec3::Zero();
    }
    // How far the direction turns at i, in radians; 0 where a window does not fit (an open end).
    [[nodiscard]] double turn(int i, int limit) const
    {
        const Vec3 in = point(i) - point(reach(i, -1, limit)), out = point(reach(i, 1, limit)) - point(i);
        if (in.norm() < m_window || out.norm() < m_window)
            return 0.0;
        return std::acos(std::clamp(in.normalized().dot(out.normalized()), -1.0, 1.0));
    }

private:
    const std::vector<Vec3>& m_p;
    bool m_cyclic;
    double m_window;
};

// --- Bézier (Schneider) ---

struct Run {
    int first, last;  // indices into the unrolled points
    Vec3 startTangent, endTangent;  // unit, pointing into the run
    bool endsAtCorner;
};

class BezierFitter {
public:
    // `runEnd`: the index of the curve's open end (its last piece ends there, not at a node), or -1 when closed
    BezierFitter(const std::vector<Vec3>& points, double tolerance, int runEnd) : m_p(points), m_tolerance(tolerance), m_runEnd(runEnd) {}

    // The pieces of one run, appended in order; a smooth node at each split.
    void fit(const Run& run)
    {
        std::vector<Run> todo{run};
        while (!todo.empty()) {
            const Run r = todo.back();
            todo.pop_back();
            int split = 0;
            if (fitRun(r, split))
                continue;
            // split at the worst point with the direction there, both sides sharing it
            const Vec3 centre = centreTangent(split, r);
            todo.push_back({split, r.last, centre, r.endTangent, r.endsAtCorner});
            todo.push_back({r.first, split, r.startTangent, -centre, false});
        }
    }

    std::vector<CubicBezier> pieces;
    std::vector<bool> smoothEnd;  // per piece: its end is a split (smooth), not a corner or an end
    double maxDeviation = 0.0;

private:
    Vec3 centreTangent(int i, const Run& r) const
    {
        const int span = std::max(1, std::min(i - r.first, r.last - i) / 4);
        const int before = std::max(r.first, i - std::max(1, span)), after = std::min(r.last, i + std::max(1, span));
        const Vec3 d = m_p[at(after)] - m_p[at(before)];
        return d.norm() > 0 ? Vec3(d.normalized()) : Vec3(m_p[at(r.last)] - m_p[at(r.first)]).normalized();
    }

    // True when the run fits one cubic (appended); else the worst point's index in `split`.
    bool fitRun(const Run& r, int& split)
    {
        const Vec3 &a = m_p[at(r.first)], &b = m_p[at(r.last)];
        const double chord = (b - a).norm();
        if (r.last - r.first == 1) {
            append({a, a + r.startTangent * chord / 3.0, b + r.endTangent * chord / 3.0, b}, 0.0, r);
            return true;
        }
        std::vector<double> u = chordParameters(r);
        CubicBezier z = leastSquares(r, u);
        auto [error, worst] = maxError(z, r, u);
        for (int iteration = 0; iteration < 6 && error > m_tolerance && error < 8.0 * m_tolerance; ++iteration) {
            reparameterize(z, r, u);
            z = leastSquares(r, u);
            std::tie(error, worst) = maxError(z, r, u);
        }
        if (error <= m_tolerance || r.last - r.first < 3) {
            append(z, error, r);
            return true;
        }
        split = std::clamp(smoothedWorst(z, r, u, worst), r.first + 1, r.last - 1);
        return false;
    }

    void append(const CubicBezier& z, double error, const Run& r)
    {
        pieces.push_back(z);
        smoothEnd.push_back(!r.endsAtCorner && r.last != m_runEnd);
        maxDeviation = std::max(maxDeviation, error);
    }

    std::vector<double> chordParameters(const Run& r) const
    {
        std::vector<double> u(at(r.last - r.first + 1), 0.0);
        for (int i = r.first + 1; i <= r.last; ++i)
            u[at(i - r.first)] = u[at(i - r.first - 1)] + (m_p[at(i)] - m_p[at(i - 1)]).norm();
        const double total = u.back();
        for (double& v : u)
            v = total > 0 ? v / total : 0.0;
        return u;
    }

    // Schneider's least squares for the two handle lengths, the tangent directions fixed.
    CubicBezier leastSquares(const Run& r, const std::vector<double>& u) const
    {
        const Vec3 &a = m_p[at(r.first)], &b = m_p[at(r.last)];
        double c00 = 0, c01 = 0, c11 = 0, x0 = 0, x1 = 0;
        for (std::size_t k = 0; k < u.size(); ++k) {
            const double t = u[k], s = 1.0 - t;
            const double b0 = s * s * s, b1 = 3 * s * s * t, b2 = 3 * s * t * t, b3 = t * t * t;
            const Vec3 A1 = r.startTangent * b1, A2 = r.endTangent * b2;
            c00 += A1.dot(A1);
            c01 += A1.dot(A2);
            c11 += A2.dot(A2);
            const Vec3 rest = m_p[at(r.first + int(k))] - (a * (b0 + b1) + b * (b2 + b3));
            x0 += A1.dot(rest);
            x1 += A2.dot(rest);
        }
        const double det = c00 * c11 - c01 * c01;
        const double chord = (b - a).norm();
        double alpha1 = 0, alpha2 = 0;
        if (std::abs(det) > 1e-12 * std::max(1.0, c00 * c11)) {
            alpha1 = (x0 * c11 - x1 * c01) / det;
            alpha2 = (c00 * x1 - c01 * x0) / det;
        }
        const double least = 1e-6 * chord;
        if (!(alpha1 > least) || !(alpha2 > least) || !std::isfinite(alpha1) || !std::isfinite(alpha2))
            alpha1 = alpha2 = chord / 3.0;  // Wu and Barsky's heuristic
        return {a, a + r.startTangent * alpha1, b + r.endTangent * alpha2, b};
    }

    // Where the curve strays most, the error averaged over a window: on noisy points the single
    // worst one is a spike of noise, and splitting there buys little.
    int smoothedWorst(const CubicBezier& z, const Run& r, const std::vector<double>& u, int worst) const
    {
        const int count = r.last - r.first + 1;
        if (count < 64)
            return worst;
        const int half = count / 32;
        std::vector<double> error(u.size());
        for (std::size_t k = 0; k < u.size(); ++k)
            error[k] = (z.point(u[k]) - m_p[at(r.first + int(k))]).norm();
        double sum = 0, best = -1;
        int index = worst;
        for (int k = 0; k < count; ++k) {
            sum += error[at(k)];
            if (k >= 2 * half + 1)
                sum -= error[at(k - 2 * half - 1)];
            if (k >= 2 * half && sum > best) {
                best = sum;
                index = r.first + k - half;
            }
        }
        return index;
    }

    std::pair<double, int> maxError(const CubicBezier& z, const Run& r, const std::vector<double>& u) const
    {
        double worst = 0;
        int index = (r.first + r.last) / 2;
        for (std::size_t k = 1; k + 1 < u.size(); ++k) {
            const double d = (z.point(u[k]) - m_p[at(r.first + int(k))]).squaredNorm();
            if (d > worst) {
                worst = d;
                index = r.first + int(k);
            }
        }
        return {std::sqrt(worst), index};
    }

    // One Newton step towards each point's nearest curve parameter.
    void reparameterize(const CubicBezier& z, const Run& r, std::vector<double>& u) const
    {
        for (std::size_t k = 1; k + 1 < u.size(); ++k) {
            const double t = u[k], s = 1.0 - t;
            const Vec3 q = z.point(t) - m_p[at(r.first + int(k))];
            const Vec3 d1 = 3.0 * (s * s * (z.c1 - z.p0) + 2 * s * t * (z.c2 - z.c1) + t * t * (z.p3 - z.c2));
            const Vec3 d2 = 6.0 * (s * (z.c2 - 2.0 * z.c1 + z.p0) + t * (z.p3 - 2.0 * z.c2 + z.c1));
            const double denominator = d1.dot(d1) + q.dot(d2);
            if (denominator > 0)
                u[k] = std::clamp(t - q.dot(d1) / denominator, 0.0, 1.0);
        }
    }

    const std::vector<Vec3>& m_p;
    double m_tolerance;
    int m_runEnd;
};

}  // namespace

FitResult fitBezier(const std::vector<Vec3>& input, const FitOptions& options)
{
    FitResult result;
    std::vector<Vec3> p = distinct(input, options.closed);
    const int n = int(p.size());
    if (n < 2 || (options.closed && n < 3))
        return result;
    const double tolerance = std::max(options.tolerance, 1e-12 * extentOf(p));
    const Windowed windowed(p, options.closed, 8.0 * tolerance);
    const int limit = 4096;  // points looked at for a window, at most
    // corners: turns sharper than the angle, the sharpest within its window
    const double threshold = options.cornerDegrees * std::numbers::pi / 180.0;
    std::vector<double> turn(at(n), 0.0);
    for (int i = 0; i < n; ++i)
        if (options.closed || (i > 0 && i + 1 < n))
            turn[at(i)] = windowed.turn(i, limit);
    std::vector<int> corners;
    for (int i = 0; i < n; ++i) {
        if (turn[at(i)] <= threshold)
            continue;
        bool sharpest = true;
        for (int j = windowed.reach(i, -1, limit); sharpest && j != i; j = windowed.wrap(j + 1))
            sharpest = turn[at(j)] < turn[at(i)] || (turn[at(j)] == turn[at(i)] && j > i);
        for (int j = windowed.reach(i, 1, limit); sharpest && j != i; j = windowed.wrap(j - 1))
            sharpest = turn[at(j)] < turn[at(i)] || (turn[at(j)] == turn[at(i)] && j > i);
        if (sharpest)
            corners.push_back(i);
    }
    result.corners = int(corners.size());
    // unroll: a closed curve starts at its first corner (or point 0) and ends there again
    const int start = options.closed && !corners.empty() ? corners.front() : 0;
    std::vector<Vec3> unrolled;
    unrolled.reserve(at(n + 1));
    for (int i = 0; i < n; ++i)
        unrolled.push_back(p[at((start + i) % n)]);
    if (options.closed)
        unrolled.push_back(unrolled.front());
    std::vector<int> breaks{0};
    for (const int c : corners)
        if (const int at_ = (c - start + n) % n; at_ != 0)
            breaks.push_back(at_);
    std::sort(breaks.begin(), breaks.end());
    breaks.push_back(int(unrolled.size()) - 1);
    // The direction leaving unrolled[from] towards unrolled[towards]: the principal axis of the points
    // within a tenth of the run (a window at least), steadier than any two noisy points.
    const auto direction = [&](int from, int towards) {
        const int step = towards > from ? 1 : -1;
        const double reachFar = std::max(8.0 * tolerance, 0.1 * (unrolled[at(towards)] - unrolled[at(from)]).norm());
        Vec3 mean = Vec3::Zero();
        int count = 0, j = from;
        for (; j != towards && (unrolled[at(j)] - unrolled[at(from)]).norm() <= reachFar; j += step, ++count)
            mean += unrolled[at(j)];
        if (count < 3)
            return Vec3((unrolled[at(towards)] - unrolled[at(from)]).normalized());
        mean /= count;
        Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
        for (int k = from; k != j; k += step)
            scatter += (unrolled[at(k)] - mean) * (unrolled[at(k)] - mean).transpose();
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> axes(scatter);
        Vec3 axis = axes.eigenvectors().col(2);
        if (axis.dot(unrolled[at(j)] - unrolled[at(from)]) < 0)
            axis = -axis;
        return axis;
    };
    BezierFitter fitter(unrolled, tolerance, options.closed && corners.empty() ? -1 : int(unrolled.size()) - 1);
    for (std::size_t r = 0; r + 1 < breaks.size(); ++r) {
        const int first = breaks[r], last = breaks[r + 1];
        const int a = (first + start) % n;
        Vec3 t1, t2;
        if (options.closed && corners.empty()) {
            const Vec3 through = windowed.through(a, limit);  // a smooth start: one tangent both ways
            t1 = through;
            t2 = -through;
        } else {
            t1 = direction(first, last);
            t2 = direction(last, first);
        }
        fitter.fit({first, last, t1, t2, options.closed ? !corners.empty() : r + 2 < breaks.size()});
    }
    // the Bézier spec: anchors, controls; a closed curve without its last anchor
    CurveSpec& spec = result.spec;
    spec.kind = CurveKind::Bezier;
    spec.closed = options.closed;
    spec.dimension = std::any_of(p.begin(), p.end(), [](const Vec3& q) { return q.z() != 0.0; }) ? 3 : 2;
    spec.points.push_back(fitter.pieces.front().p0);
    std::vector<NodeType> nodes{options.closed && corners.empty() ? NodeType::Smooth : NodeType::Corner};
    for (std::size_t k = 0; k < fitter.pieces.size(); ++k) {
        const CubicBezier& z = fitter.pieces[k];
        spec.points.insert(spec.points.end(), {z.c1, z.c2, z.p3});
        nodes.push_back(fitter.smoothEnd[k] ? NodeType::Smooth : NodeType::Corner);
    }
    if (options.closed) {
        spec.points.pop_back();
        nodes.pop_back();
    }
    if (std::any_of(nodes.begin(), nodes.end(), [](NodeType t) { return t != NodeType::Corner; }))
        spec.nodes = std::move(nodes);
    result.maxDeviation = fitter.maxDeviation;
    return result;
}

}  // namespace curves::engine
