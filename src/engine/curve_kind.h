#pragma once
// The curve kinds, their parameterizations and the facts about each kind that the rest of the
// program asks about (fewest points, locality). Names are the file format's public strings.

#include <optional>
#include <string_view>

namespace curves::engine {

enum class CurveKind { Polynomial, Function, Natural, Hermite, CatmullRom, Cardinal, Bezier, BSpline, Hobby };
enum class Parameterization { Uniform, Chordal, Centripetal };

inline constexpr CurveKind allCurveKinds[] = {
    CurveKind::Polynomial, CurveKind::Function, CurveKind::Natural, CurveKind::Hermite,
    CurveKind::CatmullRom, CurveKind::Cardinal, CurveKind::Bezier, CurveKind::BSpline, CurveKind::Hobby};
inline constexpr Parameterization allParameterizations[] = {
    Parameterization::Uniform, Parameterization::Chordal, Parameterization::Centripetal};

// File-format names: "polynomial", "function", "natural", "hermite", "catmull-rom", "cardinal",
// "bezier", "bspline", "hobby"; and "uniform", "chordal", "centripetal".
[[nodiscard]] std::string_view kindName(CurveKind kind) noexcept;
[[nodiscard]] std::optional<CurveKind> kindFromName(std::string_view name) noexcept;
[[nodiscard]] std::string_view parameterizationName(Parameterization p) noexcept;
[[nodiscard]] std::optional<Parameterization> parameterizationFromName(std::string_view name) noexcept;

// Human-readable name for messages ("Catmull-Rom spline", "Bézier curve").
[[nodiscard]] std::string_view kindTitle(CurveKind kind) noexcept;

// Graph kinds are y(x): 2-D, open, x strictly increasing.
[[nodiscard]] constexpr bool isGraphKind(CurveKind k) noexcept
{
    return k == CurveKind::Polynomial || k == CurveKind::Function;
}
// Local kinds: moving a point changes only nearby segments. Global: one solve for the whole curve.
[[nodiscard]] constexpr bool isLocalKind(CurveKind k) noexcept
{
    return !isGraphKind(k) && k != CurveKind::Natural && k != CurveKind::Hobby;
}
// Interpolating kinds pass through every point; Bézier and B-spline approximate some of them.
[[nodiscard]] constexpr bool isInterpolatingKind(CurveKind k) noexcept
{
    return k != CurveKind::Bezier && k != CurveKind::BSpline;
}
// Kinds whose knot spacing the user chooses (natural spline, Catmull-Rom).
[[nodiscard]] constexpr bool usesParameterization(CurveKind k) noexcept
{
    return k == CurveKind::Natural || k == CurveKind::CatmullRom;
}
// Kinds with start/end conditions (open curves only).
[[nodiscard]] constexpr bool usesEndConditions(CurveKind k) noexcept
{
    return k == CurveKind::Natural || k == CurveKind::Function;
}
// Kinds with a curl at each end of an open curve, and a tension at every point (Hobby's).
[[nodiscard]] constexpr bool usesCurls(CurveKind k) noexcept
{
    return k == CurveKind::Hobby;
}
// Kinds that take a direction at some points and leave the others free (a zero tangent).
[[nodiscard]] constexpr bool takesGivenDirections(CurveKind k) noexcept
{
    return k == CurveKind::Hobby;
}
// Kinds drawn in the plane only.
[[nodiscard]] constexpr bool isPlanarKind(CurveKind k) noexcept
{
    return isGraphKind(k) || k == CurveKind::Hobby;
}

// Fewest points a kind accepts: 2 open / 3 closed for interpolating kinds, Bézier 4 open / 3
// closed (and 3k+1 / 3k in general), B-spline 4 open / 3 closed.
[[nodiscard]] int minimumPoints(CurveKind kind, bool closed) noexcept;

// A single interpolating polynomial above this many points is refused: its degree would make the
// barycentric weights overflow long before the curve is of any use (chapter 14.2's argument).
inline constexpr int maxPolynomialPoints = 100;

}  // namespace curves::engine
