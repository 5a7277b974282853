#pragma once
// Hobby's splines (J. D. Hobby, "Smooth, easy to compute interpolating splines", Discrete &
// Computational Geometry 1, 1986; MetaPost's `..` and TikZ's `hobby` library): cubic Bézier
// segments through the points whose directions make Hobby's "mock curvature" continuous.
//
// Segment k runs from z_k to z_{k+1} with chord length d_k; ψ_k is the turning angle of the chords
// at z_k. The unknowns are θ_k, the angle from chord k to the curve's direction leaving z_k, and
// φ_k, the angle from the direction arriving at z_k to chord k - 1; at a smooth point
// θ_k + φ_k + ψ_k = 0, which leaves one unknown a point. Linearised about the chord, a segment
// whose handles are d/(3τ) long bends at its start and end by
//   κ⁺_k = τ_k² / d_k · ((θ_k + φ_{k+1}) / τ_{k+1} - 3 θ_k),
//   κ⁻_{k+1} = τ_{k+1}² / d_k · ((θ_k + φ_{k+1}) / τ_k - 3 φ_{k+1}),
// and the rows of the system for θ say:
//   interior z_k:  κ⁻_k = κ⁺_k;
//   open start:    κ⁺_0 = γ₀ κ⁻_1 (the curl γ₀; 1 by default, 0 straightens the end);
//   open end:      κ⁻_n = γ_n κ⁺_{n-1};
//   a direction given at z_k: θ_k is known;
//   a single segment between two curls is straight (θ_0 = θ_1 = 0, as in MetaPost: its two
//   curl rows are one equation at a curl of 1).
// (With every tension 1 the interior row is θ_{k-1}/d_{k-1} + 2(1/d_{k-1} + 1/d_k) θ_k
// + θ_{k+1}/d_k = -2ψ_k/d_{k-1} - ψ_{k+1}/d_k, MetaPost's equation.) It is tridiagonal, cyclic
// for a closed curve, and diagonally dominant for tensions of at least 3/4, so one O(n) sweep
// solves it. The handles then follow Hobby's velocity function ρ (MetaPost's; ρ/τ capped at 4):
//   c1 = z_k + ρ(θ_k, φ_{k+1}) / τ_k · R(θ_k) (z_{k+1} - z_k),
//   c2 = z_{k+1} - ρ(φ_{k+1}, θ_k) / τ_{k+1} · R(-φ_{k+1}) (z_{k+1} - z_k).
// Tension τ_k is per point (both segments at z_k); directions are the spec's tangents (a zero
// tangent leaves the point free). Hobby's construction is planar: the kind is 2-D.

#include "engine/bezier.h"

#include <vector>

namespace curves::engine {

// One row of the angle system: sub θ_{k-1} + diag θ_k + sup θ_{k+1} = rhs (indices wrap on a
// closed curve; at an open end the missing neighbour's coefficient is 0).
struct HobbyRow {
    enum class Condition { Interior, StartCurl, EndCurl, GivenDirection };
    Condition condition = Condition::Interior;
    double sub = 0.0, diag = 1.0, sup = 0.0, rhs = 0.0;
};

// What the solve works from and gives, for the Equations panel and tests: the chords' lengths
// d_k, the turning angles ψ_k (0 at an open curve's ends), the rows, and the solution θ_k and
// φ_k (φ_0 of an open curve is 0: no segment arrives there).
struct HobbySolution {
    std::vector<double> chord, psi;
    std::vector<HobbyRow> rows;
    std::vector<double> theta, phi;
};

// Requires a valid `hobby` spec (validate()); empty when a value overflows.
[[nodiscard]] HobbySolution solveHobby(const CurveSpec& spec);

// The Bézier segments (one a chord: n - 1 open, n closed); empty when the solve overflows.
[[nodiscard]] std::vector<CubicBezier> hobbySegments(const CurveSpec& spec, std::vector<CubicBezier> storage = {});

// The tension of point k (1 when the spec gives none) and the default of every point.
[[nodiscard]] double hobbyTension(const CurveSpec& spec, std::size_t k) noexcept;
inline constexpr double defaultHobbyTension = 1.0;
inline constexpr double minimumHobbyTension = 0.75;  // below it the system may not be dominant
inline constexpr double maximumHobbyTension = 1e4;   // beyond it the handles vanish
inline constexpr double maximumHobbyCurl = 1e4;       // beyond it every curl looks the same

// Hobby's velocity ρ(θ, φ) / τ: the handle leaving at angle θ towards an arrival at φ, as a
// fraction of the chord (MetaPost's formula: 1/3 for θ = φ = 0 and τ = 1; capped at 4).
[[nodiscard]] double hobbyVelocity(double theta, double phi, double tension) noexcept;

}  // namespace curves::engine
