#pragma once
// O(n) solvers for the banded systems of global splines, one right-hand column per coordinate.
// Thomas algorithm without pivoting: correct for strictly diagonally dominant matrices, which
// every spline system here is (|diag| = 2(h_{i-1} + h_i) > h_{i-1} + h_i). Cyclic systems use the
// Sherman-Morrison correction (Press et al., Numerical Recipes, 2.7), sharing one factorization.

#include "engine/curve_spec.h"

#include <vector>

namespace curves::engine {

// Row i is sub[i] x[i-1] + diag[i] x[i] + sup[i] x[i+1] (sub[0] and sup[n-1] unused unless cyclic).
struct Tridiagonal {
    std::vector<double> sub, diag, sup;
};

// Solves A X = R. rhs is taken by value and returned solved.
[[nodiscard]] std::vector<Vec3> solveTridiagonal(const Tridiagonal& a, std::vector<Vec3> rhs);

// Solves the cyclic system where sub[0] is A(0, n-1) and sup[n-1] is A(n-1, 0); n >= 3.
[[nodiscard]] std::vector<Vec3> solveCyclicTridiagonal(const Tridiagonal& a, std::vector<Vec3> rhs);

}  // namespace curves::engine
