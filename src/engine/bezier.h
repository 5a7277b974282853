#pragma once
// A cubic Bézier segment: the one geometry every output (painter path, SVG, PDF, DXF) consumes.
// Evaluation is exact in the Bernstein basis; splitting is exact (de Casteljau).

#include "engine/curve_spec.h"

#include <utility>

namespace curves::engine {

struct CubicBezier {
    Vec3 p0 = Vec3::Zero(), c1 = Vec3::Zero(), c2 = Vec3::Zero(), p3 = Vec3::Zero();

    [[nodiscard]] Vec3 point(double t) const
    {
        const double s = 1.0 - t;
        const double b0 = s * s * s, b1 = 3.0 * s * s * t, b2 = 3.0 * s * t * t, b3 = t * t * t;
        return Vec3(b0 * p0.x() + b1 * c1.x() + b2 * c2.x() + b3 * p3.x(),
                    b0 * p0.y() + b1 * c1.y() + b2 * c2.y() + b3 * p3.y(),
                    b0 * p0.z() + b1 * c1.z() + b2 * c2.z() + b3 * p3.z());
    }
    // dP/dt and d²P/dt².
    [[nodiscard]] Vec3 derivative(double t) const;
    [[nodiscard]] Vec3 secondDerivative(double t) const;
    // The two halves at t, each again a cubic Bézier (exact).
    [[nodiscard]] std::pair<CubicBezier, CubicBezier> split(double t) const;
    // The piece between parameters t0 < t1, reparameterized to [0, 1] (exact).
    [[nodiscard]] CubicBezier subsegment(double t0, double t1) const;
    [[nodiscard]] CubicBezier reversed() const { return {p3, c2, c1, p0}; }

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
};
[[nodiscard]] CubicCoefficients powerBasis(const CubicBezier& bezier);

}  // namespace curves::engine
