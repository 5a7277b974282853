// Properties every kind guarantees (docs/engine.md), on seeded random point sets, 2-D and 3-D,
// open and closed. Tolerances are relative to the curve's size (about 100 units here):
//  - interpolating kinds pass through their points (1e-12);
//  - natural and function splines are C2 at every interior knot, in their own knot parameter;
//    the Hermite family is C1; B-splines are C2; closed curves are so across the seam too (1e-9);
//  - a clamped spline given a cubic's true end slopes reproduces that cubic (1e-12);
//  - lines are reproduced; chordal and centripetal curves move with rigid motions (1e-9);
//  - Bézier pieces agree with direct, independent evaluation of each kind (1e-12 relative).

#include "engine/knots.h"
#include "support/engine_support.h"

#include <Eigen/Geometry>

#include <cmath>

using namespace curves::engine;
using curves::test::buildOrFail;
using curves::test::near;
using curves::test::randomSpec;

namespace {

constexpr CurveKind parametricKinds[] = {CurveKind::Natural, CurveKind::Hermite, CurveKind::CatmullRom,
                                         CurveKind::Cardinal, CurveKind::Bezier, CurveKind::BSpline};

// Scale of a derivative with respect to t into one with respect to the kind's knot parameter.
std::vector<double> knotScale(const CurveSpec& spec)
{
    const int segments = segmentCountFor(spec);
    if (spec.kind == CurveKind::Function || spec.kind == CurveKind::Polynomial) {
        std::vector<double> h;
        for (int i = 0; i < segments; ++i)
            h.push_back(spec.points[std::size_t(i + 1)].x() - spec.points[std::size_t(i)].x());
        return h;
    }
    if (spec.kind == CurveKind::Natural ||
        (spec.kind == CurveKind::CatmullRom && spec.parameterization != Parameterization::Uniform))
        return knotIntervals(spec.points, spec.closed, spec.parameterization);
    return std::vector<double>(std::size_t(segments), 1.0);
}

// Checks C1 (and C2 if asked) at every join, the seam of closed curves included.
void checkContinuity(const CurveSpec& spec, bool c2, double tol)
{
    const PiecewiseCurve curve = buildOrFail(spec);
    const std::vector<double> h = knotScale(spec);
    const int segments = curve.segmentCount();
    const int joins = spec.closed ? segments : segments - 1;
    for (int i = 0; i < joins; ++i) {
        const int j = (i + 1) % segments;
        const double hi = h[std::size_t(i)], hj = h[std::size_t(j)];
        QVERIFY2(near(curve.point(i, 1.0), curve.point(j, 0.0), tol), qPrintable(QString("C0 at join %1").arg(i)));
        const Vec3 d1 = curve.derivative(i, 1.0) / hi, d2 = curve.derivative(j, 0.0) / hj;
        QVERIFY2(near(d1, d2, tol * (1.0 + d1.norm())),
                 qPrintable(QString("C1 at join %1 of %2: %3 vs %4").arg(i).arg(QString::fromLatin1(kindName(spec.kind).data())).arg(curves::test::text(d1).data(), curves::test::text(d2).data())));
        if (c2) {
            const Vec3 s1 = curve.secondDerivative(i, 1.0) / (hi * hi), s2 = curve.secondDerivative(j, 0.0) / (hj * hj);
            QVERIFY2(near(s1, s2, tol * (1.0 + s1.norm())), qPrintable(QString("C2 at join %1").arg(i)));
        }
    }
}

Vec3 rigid(const Vec3& p, double angle, const Vec3& shift, bool is3d)
{
    const Eigen::Matrix3d r = is3d ? Eigen::AngleAxisd(angle, Vec3(1, 2, 3).normalized()).toRotationMatrix()
                                   : Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
    return r * p + (is3d ? shift : Vec3(shift.x(), shift.y(), 0));
}

// Cox-de Boor basis function N_{i,3}(u) on knots U (right-open spans, last span closed).
double coxDeBoor(const std::vector<double>& U, int i, int p, double u)
{
    if (p == 0) {
        const bool last = u == U.back() && U[std::size_t(i + 1)] == U.back() && U[std::size_t(i)] < U.back();
        return (U[std::size_t(i)] <= u && u < U[std::size_t(i + 1)]) || last ? 1.0 : 0.0;
    }
    double value = 0.0;
    const double a = U[std::size_t(i + p)] - U[std::size_t(i)], b = U[std::size_t(i + p + 1)] - U[std::size_t(i + 1)];
    if (a > 0)
        value += (u - U[std::size_t(i)]) / a * coxDeBoor(U, i, p - 1, u);
    if (b > 0)
        value += (U[std::size_t(i + p + 1)] - u) / b * coxDeBoor(U, i + 1, p - 1, u);
    return value;
}

// Barry-Goldman pyramid for the segment p1 -> p2 with knots t0..t3, at t in [t1, t2].
Vec3 barryGoldman(const Vec3 (&p)[4], const double (&k)[4], double t)
{
    auto lerp = [&](const Vec3& a, const Vec3& b, double ta, double tb) { return ((tb - t) * a + (t - ta) * b) / (tb - ta); };
    const Vec3 a1 = lerp(p[0], p[1], k[0], k[1]), a2 = lerp(p[1], p[2], k[1], k[2]), a3 = lerp(p[2], p[3], k[2], k[3]);
    const Vec3 b1 = lerp(a1, a2, k[0], k[2]), b2 = lerp(a2, a3, k[1], k[3]);
    return lerp(b1, b2, k[1], k[2]);
}

Vec3 hermite(const Vec3& p0, const Vec3& m0, const Vec3& p1, const Vec3& m1, double t)
{
    const double t2 = t * t, t3 = t2 * t;
    return (2 * t3 - 3 * t2 + 1) * p0 + (t3 - 2 * t2 + t) * m0 + (-2 * t3 + 3 * t2) * p1 + (t3 - t2) * m1;
}

}  // namespace

class KindProperties final : public QObject {
    Q_OBJECT
private slots:
    void interpolatingKindsPassThroughTheirPoints()
    {
        std::mt19937_64 rng(1);
        for (CurveKind kind : allCurveKinds) {
            if (!isInterpolatingKind(kind))
                continue;
            for (bool closed : {false, true})
                for (int dim : {2, 3})
                    for (Parameterization param : allParameterizations) {
                        CurveSpec spec = randomSpec(rng, kind, closed, kind == CurveKind::Polynomial ? 7 : 23, dim);
                        spec.parameterization = param;
                        const PiecewiseCurve curve = buildOrFail(spec);
                        const int n = int(spec.points.size());
                        for (int i = 0; i < curve.segmentCount(); ++i) {
                            QVERIFY(near(curve.point(i, 0.0), spec.points[std::size_t(i)], 1e-12 * 100));
                            QVERIFY(near(curve.point(i, 1.0), spec.points[std::size_t((i + 1) % n)], 1e-12 * 100));
                        }
                    }
        }
    }

    void globalSplinesAreC2AndTheHermiteFamilyC1()
    {
        std::mt19937_64 rng(2);
        for (bool closed : {false, true})
            for (int dim : {2, 3}) {
                for (Parameterization param : allParameterizations) {
                    CurveSpec natural = randomSpec(rng, CurveKind::Natural, closed, 40, dim);
                    natural.parameterization = param;
                    checkContinuity(natural, true, 1e-9);
                    CurveSpec cr = randomSpec(rng, CurveKind::CatmullRom, closed, 40, dim);
                    cr.parameterization = param;
                    checkContinuity(cr, false, 1e-9);
                }
                checkContinuity(randomSpec(rng, CurveKind::Hermite, closed, 30, dim), false, 1e-9);
                checkContinuity(randomSpec(rng, CurveKind::Cardinal, closed, 30, dim), false, 1e-9);
                checkContinuity(randomSpec(rng, CurveKind::BSpline, closed, 30, dim), true, 1e-9);
            }
        CurveSpec function = randomSpec(rng, CurveKind::Function, false, 40, 2);
        checkContinuity(function, true, 1e-9);
        function.start = {EndCondition::Type::Clamped, Vec3::Zero(), -3.0};
        function.end = {EndCondition::Type::Clamped, Vec3::Zero(), 0.5};
        checkContinuity(function, true, 1e-9);
    }

    void naturalEndsHaveZeroSecondDerivative()
    {
        std::mt19937_64 rng(3);
        for (CurveKind kind : {CurveKind::Natural, CurveKind::Function}) {
            const PiecewiseCurve curve = buildOrFail(randomSpec(rng, kind, false, 12, 2));
            QVERIFY(curve.secondDerivative(0, 0.0).norm() < 1e-9);
            QVERIFY(curve.secondDerivative(curve.segmentCount() - 1, 1.0).norm() < 1e-9);
        }
    }

    void clampedSplineWithTrueEndSlopesReproducesACubic()
    {
        auto f = [](double x) { return x * x * x - 2 * x * x + 0.5 * x + 1; };
        auto df = [](double x) { return 3 * x * x - 4 * x + 0.5; };
        CurveSpec spec;
        spec.kind = CurveKind::Function;
        for (double x : {0.0, 0.7, 1.5, 2.2, 3.0, 4.1})
            spec.points.push_back(Vec3(x, f(x), 0));
        spec.start = {EndCondition::Type::Clamped, Vec3::Zero(), df(0.0)};
        spec.end = {EndCondition::Type::Clamped, Vec3::Zero(), df(4.1)};
        const PiecewiseCurve curve = buildOrFail(spec);
        for (int s = 0; s < curve.segmentCount(); ++s)
            for (double t = 0; t <= 1.0; t += 0.125) {
                const Vec3 p = curve.point(s, t);
                QVERIFY(std::abs(p.y() - f(p.x())) < 1e-12 * 100);
            }
        // the parametric natural spline with uniform knots u = i reproduces a parametric cubic
        auto P = [](double u) { return Vec3(u * u * u - u, 2 * u - u * u, 0.5 * u * u * u); };
        auto dP = [](double u) { return Vec3(3 * u * u - 1, 2 - 2 * u, 1.5 * u * u); };
        CurveSpec natural;
        natural.kind = CurveKind::Natural;
        natural.dimension = 3;
        for (int i = 0; i < 7; ++i)
            natural.points.push_back(P(i - 3));
        natural.start = {EndCondition::Type::Clamped, dP(-3), 0};
        natural.end = {EndCondition::Type::Clamped, dP(3), 0};
        const PiecewiseCurve space = buildOrFail(natural);
        for (int s = 0; s < space.segmentCount(); ++s)
            for (double t = 0; t <= 1.0; t += 0.125)
                QVERIFY(near(space.point(s, t), P(s - 3 + t), 1e-11));
    }

    void linesAreReproduced()
    {
        const Vec3 origin(1, -2, 0), dir = Vec3(3, 4, 0).normalized();
        for (CurveKind kind : allCurveKinds) {
            CurveSpec spec;
            spec.kind = kind;
            const int n = kind == CurveKind::Bezier ? 7 : 6;
            for (int i = 0; i < n; ++i)
                spec.points.push_back(origin + (i + 0.3 * std::sin(i)) * dir);
            if (kind == CurveKind::Hermite)
                spec.tangents.assign(std::size_t(n), 2.0 * dir);
            spec.tension = 0.3;
            const PiecewiseCurve curve = buildOrFail(spec);
            for (int s = 0; s < curve.segmentCount(); ++s)
                for (double t = 0; t <= 1.0; t += 0.1) {
                    const Vec3 r = curve.point(s, t) - origin;
                    QVERIFY2((r - r.dot(dir) * dir).norm() < 1e-12 * 10, kindName(kind).data());
                }
        }
    }

    void chordalAndCentripetalCurvesFollowRigidMotions()
    {
        std::mt19937_64 rng(4);
        for (CurveKind kind : {CurveKind::Natural, CurveKind::CatmullRom})
            for (Parameterization param : {Parameterization::Chordal, Parameterization::Centripetal})
                for (bool closed : {false, true})
                    for (int dim : {2, 3}) {
                        CurveSpec spec = randomSpec(rng, kind, closed, 25, dim);
                        spec.parameterization = param;
                        CurveSpec moved = spec;
                        const Vec3 shift(17.5, -40.25, 3.0);
                        for (Vec3& p : moved.points)
                            p = rigid(p, 0.7, shift, dim == 3);
                        const PiecewiseCurve a = buildOrFail(spec), b = buildOrFail(moved);
                        for (int s = 0; s < a.segmentCount(); ++s)
                            for (double t : {0.0, 0.3, 0.5, 0.8})
                                QVERIFY(near(rigid(a.point(s, t), 0.7, shift, dim == 3), b.point(s, t), 1e-9));
                    }
    }

    void bezierPiecesAgreeWithDirectEvaluationOfEachKind()
    {
        std::mt19937_64 rng(5);
        const double tol = 1e-12 * 100;
        for (bool closed : {false, true}) {
            // Hermite family through its own basis functions
            for (CurveKind kind : {CurveKind::Hermite, CurveKind::CatmullRom, CurveKind::Cardinal}) {
                const CurveSpec spec = randomSpec(rng, kind, closed, 15, 3);
                const PiecewiseCurve curve = buildOrFail(spec);
                const int n = int(spec.points.size());
                auto P = [&](int j) {
                    if (closed)
                        return spec.points[std::size_t((j + n) % n)];
                    if (j < 0)
                        return Vec3(2 * spec.points[0] - spec.points[1]);
                    if (j >= n)
                        return Vec3(2 * spec.points[std::size_t(n - 1)] - spec.points[std::size_t(n - 2)]);
                    return spec.points[std::size_t(j)];
                };
                auto m = [&](int j) {
                    if (kind == CurveKind::Hermite)
                        return spec.tangents[std::size_t(j % n)];
                    const double s = kind == CurveKind::Cardinal ? (1 - spec.tension) / 2 : 0.5;
                    return Vec3(s * (P(j + 1) - P(j - 1)));
                };
                for (int s = 0; s < curve.segmentCount(); ++s)
                    for (double t : {0.1, 0.5, 0.9})
                        QVERIFY(near(curve.bezier()[std::size_t(s)].point(t), hermite(P(s), m(s), P(s + 1), m(s + 1), t), tol));
            }
            // Catmull-Rom with chordal knots through the Barry-Goldman pyramid
            CurveSpec cr = randomSpec(rng, CurveKind::CatmullRom, closed, 15, 2);
            cr.parameterization = Parameterization::Centripetal;
            const PiecewiseCurve crCurve = buildOrFail(cr);
            const int n = int(cr.points.size());
            for (int s = (closed ? 0 : 1); s < crCurve.segmentCount() - (closed ? 0 : 1); ++s) {
                const Vec3 p[4] = {cr.points[std::size_t((s - 1 + n) % n)], cr.points[std::size_t(s)],
                                   cr.points[std::size_t((s + 1) % n)], cr.points[std::size_t((s + 2) % n)]};
                double k[4] = {0, 0, 0, 0};
                for (int j = 1; j < 4; ++j)
                    k[j] = k[j - 1] + knotInterval(p[j - 1], p[j], cr.parameterization);
                for (double t : {0.1, 0.5, 0.9})
                    QVERIFY(near(crCurve.bezier()[std::size_t(s)].point(t), barryGoldman(p, k, k[1] + t * (k[2] - k[1])), tol));
            }
        }
        // open clamped B-spline through Cox-de Boor basis functions
        const CurveSpec bs = randomSpec(rng, CurveKind::BSpline, false, 11, 3);
        const PiecewiseCurve bsCurve = buildOrFail(bs);
        const int n = int(bs.points.size());
        std::vector<double> U;
        for (int m = 0; m < n + 4; ++m)
            U.push_back(std::clamp(m - 3, 0, n - 3));
        for (int s = 0; s < bsCurve.segmentCount(); ++s)
            for (double t : {0.0, 0.3, 0.7, 1.0}) {
                Vec3 direct = Vec3::Zero();
                for (int i = 0; i < n; ++i)
                    direct += coxDeBoor(U, i, 3, s + t) * bs.points[std::size_t(i)];
                QVERIFY(near(bsCurve.bezier()[std::size_t(s)].point(t), direct, tol));
            }
    }

    void twoPointsMakeAStraightSegment()
    {
        for (CurveKind kind : {CurveKind::Polynomial, CurveKind::Function, CurveKind::Natural, CurveKind::CatmullRom,
                               CurveKind::Cardinal}) {
            for (Parameterization param : allParameterizations) {
                CurveSpec spec;
                spec.kind = kind;
                spec.parameterization = param;
                spec.points = {Vec3(1, 2, 0), Vec3(4, 6, 0)};
                const PiecewiseCurve curve = buildOrFail(spec);
                QCOMPARE(curve.segmentCount(), 1);
                for (double t : {0.25, 0.5, 0.75})
                    QVERIFY(near(curve.point(0, t), Vec3(1 + 3 * t, 2 + 4 * t, 0), 1e-12 * 10));
            }
        }
    }

    void segmentCountsFollowTheContract()
    {
        std::mt19937_64 rng(6);
        struct Case { CurveKind kind; bool closed; int n; int segments; };
        const Case cases[] = {
            {CurveKind::Polynomial, false, 5, 4}, {CurveKind::Function, false, 5, 4}, {CurveKind::Natural, false, 5, 4},
            {CurveKind::Natural, true, 5, 5},     {CurveKind::Hermite, true, 5, 5},  {CurveKind::CatmullRom, false, 5, 4},
            {CurveKind::Cardinal, true, 5, 5},    {CurveKind::Bezier, false, 7, 2},  {CurveKind::Bezier, true, 6, 2},
            {CurveKind::BSpline, false, 5, 2},    {CurveKind::BSpline, true, 5, 5},
        };
        for (const Case& c : cases) {
            const CurveSpec spec = randomSpec(rng, c.kind, c.closed, c.n, 2);
            QCOMPARE(int(spec.points.size()), c.n);
            QCOMPARE(buildOrFail(spec).segmentCount(), c.segments);
            QCOMPARE(segmentCountFor(spec), c.segments);
        }
    }

    void parametricKindsWorkInThreeDimensions()
    {
        std::mt19937_64 rng(7);
        for (CurveKind kind : parametricKinds)
            for (bool closed : {false, true}) {
                const CurveSpec spec = randomSpec(rng, kind, closed, 13, 3);
                const PiecewiseCurve curve = buildOrFail(spec);
                QCOMPARE(curve.dimension(), 3);
                double zRange = 0;
                for (int s = 0; s < curve.segmentCount(); ++s)
                    zRange = std::max(zRange, std::abs(curve.point(s, 0.5).z()));
                QVERIFY2(zRange > 0.0, kindName(kind).data());
            }
    }
};

QTEST_APPLESS_MAIN(KindProperties)
#include "tst_kind_properties.moc"
