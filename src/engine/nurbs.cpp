#include "engine/nurbs.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>

namespace curves::engine {

namespace {

using Homogeneous = Eigen::Vector4d;  // (w x, w y, w z, w)

constexpr int maxDegree = 30;
constexpr int maxDepth = 20;            // halvings of one segment's parameter range
constexpr std::size_t maxPieces = 4'000'000;

std::size_t at(int i)
{
    return std::size_t(i);
}

bool rational(const Nurbs& c)
{
    return !c.weights.empty() && std::any_of(c.weights.begin(), c.weights.end(), [&](double w) { return w != c.weights.front(); });
}

std::vector<Homogeneous> homogeneous(const Nurbs& c)
{
    const bool weighted = rational(c);  // equal weights draw the same curve as none
    std::vector<Homogeneous> h;
    h.reserve(c.points.size());
    for (std::size_t i = 0; i < c.points.size(); ++i) {
        const double w = weighted ? c.weights[i] : 1.0;
        h.emplace_back(c.points[i].x() * w, c.points[i].y() * w, c.points[i].z() * w, w);
    }
    return h;
}

// The blossom (polar form) of span k (knots[k] < knots[k+1]) at the arguments t[0..p-1]: de Boor's
// algorithm with argument t[r-1] at level r. All t equal gives the curve's point.
Homogeneous blossom(const std::vector<Homogeneous>& P, const std::vector<double>& U, int p, int k, const double* t)
{
    Homogeneous d[maxDegree + 1];
    for (int j = 0; j <= p; ++j)
        d[j] = P[at(k - p + j)];
    for (int r = 1; r <= p; ++r)
        for (int j = p; j >= r; --j) {
            const double left = U[at(j + k - p)], right = U[at(j + 1 + k - r)];
            const double alpha = (t[r - 1] - left) / (right - left);  // right > left: the span is in between
            d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];            // exact when alpha is 0 or 1
        }
    return d[p];
}

// The Bézier segment of span k: control point j is the blossom at (a, ..., a, b, ..., b), j b's.
std::vector<Homogeneous> spanBezier(const std::vector<Homogeneous>& P, const std::vector<double>& U, int p, int k)
{
    std::vector<Homogeneous> q(at(p + 1));
    double t[maxDegree] = {};
    for (int j = 0; j <= p; ++j) {
        for (int i = 0; i < p; ++i)
            t[i] = i < p - j ? U[at(k)] : U[at(k + 1)];
        q[at(j)] = blossom(P, U, p, k, t);
    }
    return q;
}

Vec3 cartesian(const Homogeneous& h)
{
    return h.head<3>() / h.w();
}

// Point and derivative (by t in [0, 1]) of a rational Bézier segment, by de Casteljau.
std::pair<Vec3, Vec3> pointAndDerivative(const std::vector<Homogeneous>& q, double t)
{
    std::vector<Homogeneous> d = q;
    const std::size_t p = q.size() - 1;
    for (std::size_t r = 1; r < p; ++r)
        for (std::size_t j = 0; j + r <= p; ++j)
            d[j] = (1.0 - t) * d[j] + t * d[j + 1];
    const Homogeneous h = p == 0 ? d[0] : Homogeneous((1.0 - t) * d[0] + t * d[1]);
    const Homogeneous dh = p == 0 ? Homogeneous::Zero() : Homogeneous(double(p) * (d[1] - d[0]));
    const Vec3 c = cartesian(h);
    return {c, (dh.head<3>() - dh.w() * c) / h.w()};
}

// Cubic Hermite pieces within `tolerance` of the segment on [t0, t1].
void approximate(const std::vector<Homogeneous>& q, double t0, double t1, double tolerance, int depth, NurbsCubics& out)
{
    const auto [p0, d0] = pointAndDerivative(q, t0);
    const auto [p3, d3] = pointAndDerivative(q, t1);
    const double h = t1 - t0;
    const CubicBezier cubic{p0, p0 + d0 * h / 3.0, p3 - d3 * h / 3.0, p3};
    double error = 0.0;
    for (int i = 1; i < 16; ++i) {
        const double s = i / 16.0;
        error = std::max(error, (cubic.point(s) - pointAndDerivative(q, t0 + s * h).first).norm());
    }
    if (error > tolerance && depth < maxDepth && out.pieces.size() < maxPieces) {
        const double mid = 0.5 * (t0 + t1);
        approximate(q, t0, mid, tolerance, depth + 1, out);
        approximate(q, mid, t1, tolerance, depth + 1, out);
        return;
    }
    out.maxError = std::max(out.maxError, error);
    out.pieces.push_back(cubic);
}

// A non-rational segment of degree 1 to 3 as the cubic it is (degree elevation is exact).
CubicBezier elevated(const std::vector<Homogeneous>& q)
{
    const Vec3 a = q.front().head<3>(), b = q.back().head<3>();
    if (q.size() == 2)
        return {a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b};
    if (q.size() == 3) {
        const Vec3 m = q[1].head<3>();
        return {a, a + 2.0 / 3.0 * (m - a), b + 2.0 / 3.0 * (m - b), b};
    }
    return {a, q[1].head<3>(), q[2].head<3>(), b};
}

}  // namespace

std::optional<std::string> nurbsProblem(const Nurbs& c)
{
    const int p = c.degree;
    const std::size_t n = c.points.size();
    if (p < 1 || p > maxDegree)
        return "degree " + std::to_string(p) + " is not between 1 and " + std::to_string(maxDegree);
    if (n < std::size_t(p) + 1)
        return std::to_string(n) + " control points are too few for degree " + std::to_string(p);
    if (c.knots.size() != n + std::size_t(p) + 1)
        return std::to_string(c.knots.size()) + " knots, expected " + std::to_string(n + std::size_t(p) + 1) + " for " +
               std::to_string(n) + " control points of degree " + std::to_string(p);
    if (!c.weights.empty() && c.weights.size() != n)
        return std::to_string(c.weights.size()) + " weights for " + std::to_string(n) + " control points";
    for (std::size_t i = 0; i < c.knots.size(); ++i) {
        if (!std::isfinite(c.knots[i]))
            return "knot " + std::to_string(i + 1) + " is not a finite number";
        if (i > 0 && c.knots[i] < c.knots[i - 1])
            return "knot " + std::to_string(i + 1) + " is smaller than the one before";
    }
    for (const double w : c.weights)
        if (!(w > 0) || !std::isfinite(w))
            return "a weight is not a positive number";
    for (const Vec3& q : c.points)
        if (!q.allFinite())
            return "a control point is not finite";
    if (!(c.knots[at(p)] < c.knots[n]))
        return "the knots leave no parameter range to draw (knot " + std::to_string(p + 1) + " equals knot " + std::to_string(n + 1) + ")";
    for (std::size_t i = std::size_t(p) + 1; i < n;) {  // inside the domain, a knot repeated more than p times breaks the curve
        std::size_t j = i;
        while (j + 1 < n && c.knots[j + 1] == c.knots[i])
            ++j;
        if (j - i + 1 > std::size_t(p))
            return "knot " + std::to_string(i + 1) + " repeats " + std::to_string(j - i + 1) + " times, more than the degree: the curve breaks there";
        i = j + 1;
    }
    return std::nullopt;
}

Vec3 nurbsPoint(const Nurbs& c, double u)
{
    const int p = c.degree, n = int(c.points.size());
    u = std::clamp(u, c.knots[at(p)], c.knots[at(n)]);
    int k = p;
    while (k + 1 < n && (c.knots[at(k + 1)] <= u || c.knots[at(k + 1)] == c.knots[at(k)]))
        ++k;
    while (k > p && !(c.knots[at(k)] < c.knots[at(k + 1)]))
        --k;  // u at the end: the last span that is not empty
    // only the span's p + 1 control points, placed where blossom() reads them
    const bool weighted = rational(c);
    std::vector<Homogeneous> h(at(k + 1));
    for (int i = k - p; i <= k; ++i) {
        const double w = weighted ? c.weights[at(i)] : 1.0;
        h[at(i)] = Homogeneous(c.points[at(i)].x() * w, c.points[at(i)].y() * w, c.points[at(i)].z() * w, w);
    }
    double t[maxDegree] = {};
    std::fill(t, t + p, u);
    return cartesian(blossom(h, c.knots, p, k, t));
}

NurbsCubics nurbsToCubics(const Nurbs& c, double tolerance)
{
    NurbsCubics out;
    const int p = c.degree, n = int(c.points.size());
    const std::vector<Homogeneous> h = homogeneous(c);
    const bool approximated = rational(c) || p > 3;
    out.exact = !approximated;
    for (int k = p; k < n; ++k) {
        if (!(c.knots[at(k)] < c.knots[at(k + 1)]))
            continue;  // an empty span draws nothing
        const std::vector<Homogeneous> q = spanBezier(h, c.knots, p, k);
        if (!approximated)
            out.pieces.push_back(elevated(q));
        else
            approximate(q, 0.0, 1.0, tolerance, 0, out);
    }
    for (std::size_t i = 1; i < out.pieces.size(); ++i)
        out.pieces[i].p0 = out.pieces[i - 1].p3;  // one point where pieces meet (they agree to rounding)
    return out;
}

}  // namespace curves::engine
