#pragma once
// The chapter's linear systems M a = y, assembled densely with labelled rows, so a student can
// watch them (the designer's Equations panel). They are for display and for cross-checking: the
// curve itself is always built by the O(n) solvers. Solving a system densely gives the same curve.
//   Vandermonde         14.1  polynomial: a + b x + c x² + ... through every point
//   GlobalCubic         14.2  function: f_i(x) = a_i + b_i x + c_i x² + d_i x³, 4 unknowns a segment
//   ParameterizedCubic  14.3  function, natural: f_i(t) = y_i + b_i t + c_i t² + d_i t³, 3 unknowns
//   HermiteBasis        14.5  local kinds: per segment [1 0 0 0; 1 1 1 1; 0 1 0 0; 0 1 2 3]
//   HobbyAngles               hobby (not the chapter's): the tridiagonal system for the angles θ_k
// Rows follow the chapter's order (docs/engine.md), with the errata's corrections.

#include "engine/curve_spec.h"

#include <Eigen/Core>

#include <optional>
#include <string>
#include <vector>

namespace curves::engine {

enum class SystemForm { Vandermonde, GlobalCubic, ParameterizedCubic, HermiteBasis, HobbyAngles };

struct LinearSystem {
    SystemForm form = SystemForm::Vandermonde;
    std::string title;                   // "Global cubic pieces (14.2): f_i(x) = a_i + b_i x + ..."
    Eigen::MatrixXd matrix;              // M, square
    Eigen::MatrixXd rhs;                 // y, one column per entry of `columns`
    std::vector<std::string> rowLabels;  // "f0(2) = 2", "C1 at x = 2", "slope at x = 8"
    std::vector<std::string> unknowns;   // "a0", "b0", ...
    std::vector<std::string> columns;    // {"y"} or {"x", "y"} or {"x", "y", "z"}
};

// The forms that describe a kind, the chapter's preferred one first.
[[nodiscard]] std::vector<SystemForm> chapterForms(CurveKind kind);

// The system for a valid spec, or nothing if the form does not describe the kind or the curve has
// more than maxSegments segments (dense systems grow as the square).
[[nodiscard]] std::optional<LinearSystem> chapterSystem(const CurveSpec& spec, SystemForm form,
                                                        int maxSegments = 64);

// a = M⁻¹ y by dense LU with partial pivoting (Eigen), one column per coordinate.
[[nodiscard]] Eigen::MatrixXd solveDense(const LinearSystem& system);

}  // namespace curves::engine
