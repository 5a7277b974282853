#include "engine/tridiagonal.h"

#include <cstddef>

namespace curves::engine {

namespace {

// Forward elimination factors of the Thomas algorithm: modified super-diagonal and the reciprocal
// pivots, so each right-hand side costs multiplications only.
struct Factors {
    std::vector<double> upper;     // c'_i
    std::vector<double> inversePivot;
};

Factors factor(const std::vector<double>& sub, const std::vector<double>& diag,
               const std::vector<double>& sup)
{
    const std::size_t n = diag.size();
    Factors f{std::vector<double>(n), std::vector<double>(n)};
    double previousUpper = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const double pivot = diag[i] - (i > 0 ? sub[i] * previousUpper : 0.0);
        const double inv = 1.0 / pivot;
        f.inversePivot[i] = inv;
        previousUpper = i + 1 < n ? sup[i] * inv : 0.0;
        f.upper[i] = previousUpper;
    }
    return f;
}

template <typename T>
void substitute(const Factors& f, const std::vector<double>& sub, std::vector<T>& x)
{
    const std::size_t n = x.size();
    x[0] = x[0] * f.inversePivot[0];
    for (std::size_t i = 1; i < n; ++i)
        x[i] = (x[i] - sub[i] * x[i - 1]) * f.inversePivot[i];
    for (std::size_t i = n - 1; i-- > 0;)
        x[i] = x[i] - f.upper[i] * x[i + 1];
}

}  // namespace

std::vector<Vec3> solveTridiagonal(const Tridiagonal& a, std::vector<Vec3> rhs)
{
    if (rhs.empty())
        return rhs;
    const Factors f = factor(a.sub, a.diag, a.sup);
    substitute(f, a.sub, rhs);
    return rhs;
}

std::vector<Vec3> solveCyclicTridiagonal(const Tridiagonal& a, std::vector<Vec3> rhs)
{
    const std::size_t n = rhs.size();
    const double top = a.sub[0];         // A(0, n-1)
    const double bottom = a.sup[n - 1];  // A(n-1, 0)
    // A = B + u v^T with u = (gamma, 0, ..., bottom), v = (1, 0, ..., top / gamma)
    const double gamma = -a.diag[0];
    std::vector<double> diag = a.diag;
    diag[0] -= gamma;
    diag[n - 1] -= bottom * top / gamma;
    const Factors f = factor(a.sub, diag, a.sup);
    substitute(f, a.sub, rhs);
    std::vector<double> z(n, 0.0);
    z[0] = gamma;
    z[n - 1] = bottom;
    substitute(f, a.sub, z);
    const double denominator = 1.0 + z[0] + top * z[n - 1] / gamma;
    const Vec3 numerator = rhs[0] + (top / gamma) * rhs[n - 1];
    const Vec3 fact = numerator / denominator;
    for (std::size_t i = 0; i < n; ++i)
        rhs[i] -= z[i] * fact;
    return rhs;
}

}  // namespace curves::engine
