#pragma once
// O(n) solvers for the banded systems of global splines, one right-hand column per coordinate.
// Thomas algorithm without pivoting: correct for strictly diagonally dominant matrices, which
// every spline system here is (|diag| = 2(h_{i-1} + h_i) > h_{i-1} + h_i). Cyclic systems use the
// Sherman-Morrison correction (Press et al., Numerical Recipes, 2.7) on the same elimination.
// Rows come from a callable, so no matrix is stored, and the solvers work in caller-chosen
// storage (a Workspace), so a spline can solve inside its own output buffer: one division per
// row, no allocation.

#include "engine/curve_spec.h"

#include <vector>

namespace curves::engine {

// Row i reads sub x[i-1] + diag x[i] + sup x[i+1] = rhs. For a cyclic system row 0's `sub` is
// A(0, n-1) and row n-1's `sup` is A(n-1, 0); otherwise they are ignored.
struct TridiagonalRow {
    double sub = 0.0, diag = 1.0, sup = 0.0;
    Vec3 rhs = Vec3::Zero();
};

// Storage for the solvers: x(i) ends as the solution, upper(i) and z(i) are scratch.
struct VectorWorkspace {
    explicit VectorWorkspace(std::size_t n) : xs(n), uppers(n), zs(n) {}
    Vec3& x(std::size_t i) { return xs[i]; }
    double& upper(std::size_t i) { return uppers[i]; }
    double& z(std::size_t i) { return zs[i]; }
    std::vector<Vec3> xs;
    std::vector<double> uppers, zs;
};

// Solves the n-row system whose row i is row(i) (called once per row, in order); the solution
// is left in work.x(i). Cost O(n).
template <typename RowFn, typename Work>
void solveTridiagonalIn(std::size_t n, RowFn&& row, Work& work)
{
    double previousUpper = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        const TridiagonalRow r = row(i);
        const double sub = i > 0 ? r.sub : 0.0;
        const double inv = 1.0 / (r.diag - sub * previousUpper);
        work.x(i) = i > 0 ? Vec3((r.rhs - sub * work.x(i - 1)) * inv) : Vec3(r.rhs * inv);
        previousUpper = work.upper(i) = r.sup * inv;
    }
    for (std::size_t i = n - 1; i-- > 0;)
        work.x(i) -= work.upper(i) * work.x(i + 1);
}

// The cyclic system (n >= 3): A = B + u v^T with u = (gamma, 0, ..., A(n-1,0)),
// v = (1, 0, ..., A(0,n-1) / gamma), gamma = -diag_0. One sweep solves B y = r into x(i) and
// B z = u into z(i); the solution is x(i) - z(i) * f with the returned f = (v.y) / (1 + v.z).
template <typename RowFn, typename Work>
[[nodiscard]] Vec3 solveCyclicTridiagonalIn(std::size_t n, RowFn&& row, Work& work)
{
    double top = 0.0, gamma = 0.0, previousUpper = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
        TridiagonalRow r = row(i);
        double u = 0.0, sub = r.sub;
        if (i == 0) {
            top = r.sub;
            gamma = -r.diag;
            r.diag -= gamma;
            u = gamma;
            sub = 0.0;
        }
        if (i + 1 == n) {
            r.diag -= r.sup * top / gamma;
            u = r.sup;
        }
        const double inv = 1.0 / (r.diag - sub * previousUpper);
        work.x(i) = i > 0 ? Vec3((r.rhs - sub * work.x(i - 1)) * inv) : Vec3(r.rhs * inv);
        work.z(i) = (u - (i > 0 ? sub * work.z(i - 1) : 0.0)) * inv;
        previousUpper = work.upper(i) = r.sup * inv;
    }
    for (std::size_t i = n - 1; i-- > 0;) {
        work.x(i) -= work.upper(i) * work.x(i + 1);
        work.z(i) -= work.upper(i) * work.z(i + 1);
    }
    return (work.x(0) + (top / gamma) * work.x(n - 1)) / (1.0 + work.z(0) + top * work.z(n - 1) / gamma);
}

// Convenience forms returning the solution.
template <typename RowFn>
[[nodiscard]] std::vector<Vec3> solveTridiagonal(std::size_t n, RowFn&& row)
{
    VectorWorkspace work(n);
    solveTridiagonalIn(n, row, work);
    return std::move(work.xs);
}

template <typename RowFn>
[[nodiscard]] std::vector<Vec3> solveCyclicTridiagonal(std::size_t n, RowFn&& row)
{
    VectorWorkspace work(n);
    const Vec3 f = solveCyclicTridiagonalIn(n, row, work);
    for (std::size_t i = 0; i < n; ++i)
        work.xs[i] -= work.zs[i] * f;
    return std::move(work.xs);
}

}  // namespace curves::engine
