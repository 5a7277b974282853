// PiecewiseCurve for the polynomial kind: the barycentric polynomial drawn as cubic Hermite
// pieces built from its exact values and derivatives. Exact up to degree 3 (Hermite
// interpolation reproduces cubics); above, each segment is halved until every piece is within
// approximationTolerance x (the curve's extent, sampled) of the polynomial at 7 interior samples.

#include "engine/piecewise_curve.h"

#include <algorithm>
#include <cmath>

namespace curves::engine {

namespace {

constexpr int maxHalvings = 12;  // at most 4096 pieces per segment

struct Sampler {
    const BarycentricPolynomial& poly;
    double x0, x1;  // the segment

    [[nodiscard]] double x(double t) const { return std::lerp(x0, x1, t); }
    // The Hermite piece over segment parameters [ta, tb], as a Bézier in (x, y).
    [[nodiscard]] CubicBezier piece(double ta, double tb) const
    {
        const double xa = x(ta), xb = x(tb), dx = xb - xa;
        const Vec3 pa(xa, poly.value(xa), 0.0), pb(xb, poly.value(xb), 0.0);
        return fromHermite(pa, Vec3(dx, dx * poly.derivative(xa), 0.0), pb,
                           Vec3(dx, dx * poly.derivative(xb), 0.0));
    }
    // Largest |y| gap between a piece and the polynomial (x agrees: both are linear in t).
    [[nodiscard]] double error(const CubicBezier& z, double ta, double tb) const
    {
        double worst = 0.0;
        for (int k = 1; k < 8; ++k) {
            const double s = k / 8.0;
            const double exact = poly.value(x(std::lerp(ta, tb, s)));
            worst = std::max(worst, std::abs(z.point(s).y() - exact));
        }
        return worst;
    }
};

}  // namespace

std::optional<SpecError> PiecewiseCurve::buildPolynomial(const CurveSpec& spec)
{
    const std::size_t n = spec.points.size();
    std::vector<double> xs(n), ys(n);
    for (std::size_t i = 0; i < n; ++i) {
        xs[i] = spec.points[i].x();
        ys[i] = spec.points[i].y();
    }
    m_knotX = xs;
    m_polynomial = BarycentricPolynomial(xs, ys);
    const int degree = m_polynomial.degree();
    const bool exact = degree <= 3;
    // the tolerance is relative to the curve's own extent, which can dwarf the points' (Runge);
    // the same samples measure how much the polynomial amplifies rounding (Lebesgue function)
    double yMin = *std::min_element(ys.begin(), ys.end()), yMax = *std::max_element(ys.begin(), ys.end());
    double conditioning = 1.0;
    if (!exact)
        for (std::size_t i = 0; i + 1 < n; ++i)
            for (int k = 1; k < 16; ++k) {
                const double x = std::lerp(xs[i], xs[i + 1], k / 16.0);
                const double y = m_polynomial.value(x);
                yMin = std::min(yMin, y);
                yMax = std::max(yMax, y);
                conditioning = std::max(conditioning, m_polynomial.lebesgue(x));
            }
    if (!(conditioning <= maxPolynomialConditioning))
        return SpecError{"points", -1,
                         "a single polynomial through these " + std::to_string(n) +
                             " points cannot be computed reliably: between the points it amplifies rounding errors about 1e" +
                             formatNumber(std::round(std::log10(conditioning))) +
                             " times; use fewer points or a function spline"};
    const double tolerance = approximationTolerance * std::hypot(xs.back() - xs.front(), yMax - yMin);

    m_bezier.clear();
    if (!exact)
        m_pieceStart.push_back(0);
    for (std::size_t i = 0; i + 1 < n; ++i) {
        const Sampler sampler{m_polynomial, xs[i], xs[i + 1]};
        if (exact) {
            m_bezier.push_back(sampler.piece(0.0, 1.0));
            continue;
        }
        // depth-first halving, emitting pieces left to right
        std::vector<std::pair<double, int>> stack{{1.0, 0}};
        double ta = 0.0;
        while (!stack.empty()) {
            const auto [tb, depth] = stack.back();
            const CubicBezier z = sampler.piece(ta, tb);
            const double err = sampler.error(z, ta, tb);
            if (err > tolerance && depth < maxHalvings && std::isfinite(err)) {
                stack.back().second = depth + 1;  // both halves are one level deeper
                stack.push_back({0.5 * (ta + tb), depth + 1});
                continue;
            }
            stack.pop_back();
            m_bezier.push_back(z);
            m_approximationError = std::max(m_approximationError, err);
            ta = tb;
        }
        m_pieceStart.push_back(static_cast<int>(m_bezier.size()));
    }
    if (!exact)
        m_warnings.push_back("a single polynomial of degree " + std::to_string(degree) +
                             " swings between its points, more so as the degree grows (chapter "
                             "14.2); a function spline follows the points smoothly. Drawn as " +
                             std::to_string(m_bezier.size()) + " cubic pieces within " +
                             formatNumber(m_approximationError) + " of the exact polynomial.");
    return std::nullopt;
}

}  // namespace curves::engine
