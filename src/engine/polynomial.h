#pragma once
// The single interpolating polynomial y(x) of degree n-1 through n points (chapter 14.1), in the
// barycentric form of Berrut & Trefethen (SIAM Review 46, 2004): O(n) per evaluation, backward
// stable, no Vandermonde solve. Derivatives interpolate the exact derivative values at the nodes,
// which the differentiation matrix D_kj = (w_j / w_k) / (x_k - x_j) gives (O(n²) once).

#include <vector>

namespace curves::engine {

class BarycentricPolynomial {
public:
    BarycentricPolynomial() = default;
    // x strictly increasing, y the same size (at least 1 point).
    BarycentricPolynomial(std::vector<double> x, std::vector<double> y);

    [[nodiscard]] int degree() const noexcept { return static_cast<int>(m_x.size()) - 1; }
    [[nodiscard]] double value(double x) const { return interpolate(m_y, x); }
    [[nodiscard]] double derivative(double x) const { return interpolate(m_dy, x); }
    [[nodiscard]] double secondDerivative(double x) const { return interpolate(m_d2y, x); }
    [[nodiscard]] double thirdDerivative(double x) const { return interpolate(m_d3y, x); }
    // The Lebesgue function sum |l_j(x)|: how much rounding in the values is amplified at x.
    [[nodiscard]] double lebesgue(double x) const;

    friend bool operator==(const BarycentricPolynomial&, const BarycentricPolynomial&) = default;

private:
    [[nodiscard]] double interpolate(const std::vector<double>& values, double x) const;
    [[nodiscard]] std::vector<double> differentiate(const std::vector<double>& values) const;

    std::vector<double> m_x, m_w;        // nodes and barycentric weights (scaled; only ratios matter)
    std::vector<double> m_y, m_dy, m_d2y, m_d3y;  // values and the first three derivatives at the nodes
};

}  // namespace curves::engine
