#include "engine/polynomial.h"

#include <cmath>

namespace curves::engine {

BarycentricPolynomial::BarycentricPolynomial(std::vector<double> x, std::vector<double> y)
    : m_x(std::move(x)), m_y(std::move(y))
{
    const std::size_t n = m_x.size();
    // w_j = 1 / prod_{k != j} (x_j - x_k), each factor divided by a quarter of the interval
    // length (the "capacity" scaling) so the products stay within range for large n.
    const double scale = n > 1 ? (m_x.back() - m_x.front()) / 4.0 : 1.0;
    m_w.assign(n, 1.0);
    for (std::size_t j = 0; j < n; ++j) {
        double product = 1.0;
        for (std::size_t k = 0; k < n; ++k)
            if (k != j)
                product *= (m_x[j] - m_x[k]) / scale;
        m_w[j] = 1.0 / product;
    }
    m_dy = differentiate(m_y);
    m_d2y = differentiate(m_dy);
    m_d3y = differentiate(m_d2y);
}

std::vector<double> BarycentricPolynomial::differentiate(const std::vector<double>& values) const
{
    const std::size_t n = m_x.size();
    std::vector<double> result(n, 0.0);
    for (std::size_t k = 0; k < n; ++k) {
        double sum = 0.0;
        for (std::size_t j = 0; j < n; ++j)
            if (j != k)
                sum += (m_w[j] / m_w[k]) * (values[j] - values[k]) / (m_x[k] - m_x[j]);
        result[k] = sum;
    }
    return result;
}

double BarycentricPolynomial::interpolate(const std::vector<double>& values, double x) const
{
    double numerator = 0.0, denominator = 0.0;
    for (std::size_t j = 0; j < m_x.size(); ++j) {
        const double dx = x - m_x[j];
        if (dx == 0.0)
            return values[j];  // at a node the formula is 0/0; the value is known
        const double c = m_w[j] / dx;
        numerator += c * values[j];
        denominator += c;
    }
    return numerator / denominator;
}

}  // namespace curves::engine

namespace curves::engine {

double BarycentricPolynomial::lebesgue(double x) const
{
    double absolute = 0.0, signedSum = 0.0;
    for (std::size_t j = 0; j < m_x.size(); ++j) {
        const double dx = x - m_x[j];
        if (dx == 0.0)
            return 1.0;
        absolute += std::abs(m_w[j] / dx);
        signedSum += m_w[j] / dx;
    }
    return absolute / std::abs(signedSum);
}

}  // namespace curves::engine
