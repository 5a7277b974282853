#pragma once
// A cubic Bézier segment: the one geometry every output (painter path, SVG, PDF, DXF) consumes.
// Evaluation is exact in the Bernstein basis; splitting is exact (de Casteljau).

#include "engine/curve_spec.h"

#include <utility>

// Hot evaluation paths must inline into sampling loops, where GCC's -O2 heuristics would not.
#if defined(__GNUC__)
#define CURVES_ALWAYS_INLINE [[gnu::always_inline]] inline
#else
#define CURVES_ALWAYS_INLINE inline
#endif

namespace curves::engine {

struct CubicBezier {
    Vec3 p0 = Vec3::Zero(), c1 = Vec3::Zero(), c2 = Vec3::Zero(), p3 = Vec3::Zero();

    // Horner's rule in the power basis about the nearer end (t from p0, or 1 - t from p3): both
    // ends are exact, half the work of the Bernstein form, within a few ulps of it elsewhere.
    [[nodiscard]] CURVES_ALWAYS_INLINE Vec3 point(double t) const;
    // dP/dt, d²P/dt² and d³P/dt³ (constant on a cubic).
    [[nodiscard]] Vec3 derivative(double t) const;
    [[nodiscard]] Vec3 secondDerivative(double t) const;
    [[nodiscard]] Vec3 thirdDerivative() const { return 6.0 * (p3 - 3.0 * c2 + 3.0 * c1 - p0); }
    // The two halves at t, each again a cubic Bézier (exact).
    [[nodiscard]] std::pair<CubicBezier, CubicBezier> split(double t) const;
    // The piece between parameters t0 < t1, reparameterized to [0, 1] (exact).
    [[nodiscard]] CubicBezier subsegment(double t0, double t1) const;
    [[nodiscard]] CubicBezier reversed() const { return {p3, c2, c1, p0}; }
    [[nodiscard]] bool allFinite() const { return p0.allFinite() && c1.allFinite() && c2.allFinite() && p3.allFinite(); }

    friend bool operator==(const CubicBezier&, const CubicBezier&) = default;
};

// Cubic Hermite piece P(0) = p0, P'(0) = m0, P(1) = p1, P'(1) = m1 as a Bézier (exact).
[[nodiscard]] inline CubicBezier fromHermite(const Vec3& p0, const Vec3& m0, const Vec3& p1,
                                             const Vec3& m1)
{
    return {p0, p0 + m0 / 3.0, p1 - m1 / 3.0, p1};
}

// Power-basis coefficients a + b t + c t² + d t³ of a Bézier (the chapter's form).
struct CubicCoefficients {
    Vec3 a, b, c, d;
    [[nodiscard]] CURVES_ALWAYS_INLINE Vec3 at(double t) const { return a + t * (b + t * (c + t * d)); }
};
[[nodiscard]] CURVES_ALWAYS_INLINE CubicCoefficients powerBasis(const CubicBezier& z)
{
    return {z.p0, 3.0 * (z.c1 - z.p0), 3.0 * (z.p0 - 2.0 * z.c1 + z.c2), z.p3 - z.p0 + 3.0 * (z.c1 - z.c2)};
}

Vec3 CubicBezier::point(double t) const
{
    return t <= 0.5 ? powerBasis(*this).at(t) : powerBasis(reversed()).at(1.0 - t);
}

}  // namespace curves::engine
