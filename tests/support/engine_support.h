#pragma once
// Helpers shared by the engine tests: seeded random specs and tolerant comparisons.

#include "engine/piecewise_curve.h"

#include <QTest>

#include <random>
#include <variant>

namespace curves::test {

using engine::CurveKind;
using engine::CurveSpec;
using engine::PiecewiseCurve;
using engine::Vec3;

// Builds and fails the test with the engine's message if the spec is refused.
inline PiecewiseCurve buildOrFail(const CurveSpec& spec)
{
    engine::BuildResult r = PiecewiseCurve::build(spec);
    if (const auto* e = std::get_if<engine::SpecError>(&r)) {
        QTest::qFail(("build failed: " + e->describe()).c_str(), __FILE__, __LINE__);
        return {};
    }
    return std::get<PiecewiseCurve>(std::move(r));
}

inline bool near(const Vec3& a, const Vec3& b, double tol)
{
    return (a - b).norm() <= tol;
}

inline QByteArray text(const Vec3& v)
{
    return QByteArray("(") + QByteArray::number(v.x(), 'g', 17) + ", " + QByteArray::number(v.y(), 'g', 17) +
           ", " + QByteArray::number(v.z(), 'g', 17) + ")";
}

// A smooth random walk: steps of length 1..3 turning by at most 60 degrees, in the plane or 3-D.
inline std::vector<Vec3> randomPath(std::mt19937_64& rng, int n, int dimension)
{
    std::uniform_real_distribution<double> turn(-1.0, 1.0), step(1.0, 3.0);
    std::vector<Vec3> points;
    Vec3 p = Vec3::Zero(), dir(1.0, 0.0, 0.0);
    for (int i = 0; i < n; ++i) {
        points.push_back(p);
        const double a = turn(rng);
        dir = Vec3(std::cos(a) * dir.x() - std::sin(a) * dir.y(), std::sin(a) * dir.x() + std::cos(a) * dir.y(),
                   dimension == 3 ? dir.z() + 0.5 * turn(rng) : 0.0)
                  .normalized();
        p += step(rng) * dir;
    }
    return points;
}

// A valid random spec of the given kind (point count fitted to the kind's rules).
inline CurveSpec randomSpec(std::mt19937_64& rng, CurveKind kind, bool closed, int n, int dimension)
{
    CurveSpec spec;
    spec.kind = kind;
    spec.closed = closed && !engine::isGraphKind(kind);
    spec.dimension = engine::isPlanarKind(kind) ? 2 : dimension;
    if (kind == CurveKind::Bezier)
        n = spec.closed ? std::max(3, n - n % 3) : std::max(4, n - (n - 1) % 3);
    n = std::max(n, engine::minimumPoints(kind, spec.closed));
    spec.points = randomPath(rng, n, spec.dimension);
    if (engine::isGraphKind(kind))
        for (int i = 0; i < n; ++i)  // x strictly increasing
            spec.points[std::size_t(i)].x() = i + 0.5 * std::sin(i);
    std::uniform_real_distribution<double> u(-2.0, 2.0);
    if (kind == CurveKind::Hermite)
        for (int i = 0; i < n; ++i)
            spec.tangents.push_back(Vec3(u(rng), u(rng), spec.dimension == 3 ? u(rng) : 0.0));
    spec.tension = kind == CurveKind::Cardinal ? 0.4 * u(rng) : 0.0;
    return spec;
}

}  // namespace curves::test
