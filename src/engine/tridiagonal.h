#pragma once
// O(n) solvers for the banded systems of global splines, one right-hand column per coordinate.
// Thomas algorithm without pivoting: correct for strictly diagonally dominant matrices, which
// every spline system here is (|diag| = 2(h_{i-1} + h_i) > h_{i-1} + h_i). Cyclic systems use the
// Sherman-Morrison correction (Press et al., Numerical Recipes, 2.7) on the same elimination.
// The running x_{i-1} stays in registers: reloading it from the workspace puts a store-to-load
// round trip on the loop's critical chain, which measured 1.6x slower.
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
    double upper = 0.0;     // c'_{i-1}
    Vec3 x = Vec3::Zero();  // x_{i-1}: carried in registers, not reloaded from the workspace
    for (std::size_t i = 0; i < n; ++i) {
        const TridiagonalRow r = row(i);
        const double sub = i > 0 ? r.sub : 0.0;
        const double inv = 1.0 / (r.diag - sub * upper);
        x = (r.rhs - sub * x) * inv;
        upper = r.sup * inv;
        work.x(i) = x;
        work.upper(i) = upper;
    }
    for (std::size_t i = n - 1; i-- > 0;) {
        x = work.x(i) - work.upper(i) * x;
        work.x(i) = x;
    }
}

// The cyclic system (n >= 3): A = B + u v^T with u = (gamma, 0, ..., A(n-1,0)),
// v = (1, 0, ..., A(0,n-1) / gamma), gamma = -diag_0. One sweep solves B y = r into x(i) and
// B z = u into z(i); the solution is x(i) - z(i) * f with the returned f = (v.y) / (1 + v.z).
template <typename RowFn, typename Work>
[[nodiscard]] Vec3 solveCyclicTridiagonalIn(std::size_t n, RowFn&& row, Work& work)
{
    double top = 0.0, gamma = 0.0, z = 0.0, upper = 0.0;
    Vec3 x = Vec3::Zero();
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
        const double inv = 1.0 / (r.diag - sub * upper);
        x = (r.rhs - sub * x) * inv;
        z = (u - sub * z) * inv;
        upper = r.sup * inv;
        work.x(i) = x;
        work.z(i) = z;
        work.upper(i) = upper;
    }
    const Vec3 xLast = x;
    const double zLast = z;
    for (std::size_t i = n - 1; i-- > 0;) {
        const double c = work.upper(i);
        x = work.x(i) - c * x;
        z = work.z(i) - c * z;
        work.x(i) = x;
        work.z(i) = z;
    }
    return (x + (top / gamma) * xLast) / (1.0 + z + top * zLast / gamma);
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
