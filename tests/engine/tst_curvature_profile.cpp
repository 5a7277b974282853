// The Curvature panel's profile: on y = x² the curvature peaks at the vertex with 2 and falls to
// 2 / 5^(3/2) at x = ±1, the arc lengths are the closed form's, a straight Bézier with uneven
// speed has none, places and lengths convert both ways, and a space curve carries its torsion.

#include "engine/analysis.h"
#include "engine/curvature_profile.h"
#include "engine/curve_measures.h"
#include "support/engine_support.h"

#include <QTest>

#include <cmath>
#include <random>

using namespace curves::engine;
using curves::test::buildOrFail;

namespace {

PiecewiseCurve parabola()  // y = x², x from -1 to 1, two Bézier pieces with t linear in x
{
    CurveSpec spec;
    spec.kind = CurveKind::Bezier;
    spec.points = {Vec3(-1, 1, 0), Vec3(-2.0 / 3, 1.0 / 3, 0), Vec3(-1.0 / 3, 0, 0), Vec3(0, 0, 0),
                   Vec3(1.0 / 3, 0, 0), Vec3(2.0 / 3, 1.0 / 3, 0), Vec3(1, 1, 0)};
    return buildOrFail(spec);
}

double F(double x)  // arc length of y = x² from 0 to x
{
    return x * std::sqrt(1 + 4 * x * x) / 2 + std::asinh(2 * x) / 4;
}

}  // namespace

class CurvatureProfileTest final : public QObject {
    Q_OBJECT

private slots:
    void parabolaAgainstItsClosedForms()
    {
        const PiecewiseCurve curve = parabola();
        const CurvatureProfile p = curvatureProfile(curve, 200);
        QVERIFY(!p.spatial);
        QCOMPARE(p.samples.size(), std::size_t(2 * 64 + 1));  // at most 64 a segment
        QVERIFY(std::abs(p.length - 2 * F(1)) < 1e-12);
        QCOMPARE(p.joints.size(), std::size_t(1));
        QVERIFY(std::abs(p.joints[0] - F(1)) < 1e-12);
        const ProfileSample& top = p.samples[std::size_t(p.maximum)];
        QVERIFY(curve.point(top.segment, top.t).norm() < 1e-15);  // the vertex, as either segment's end
        QVERIFY(std::abs(top.kappa - 2.0) < 1e-12);
        QVERIFY(std::abs(p.samples[std::size_t(p.minimum)].kappa - 2.0 / std::pow(5.0, 1.5)) < 1e-12);
        for (const ProfileSample& s : p.samples) {
            const double x = s.segment == 0 ? s.t - 1.0 : s.t;
            QVERIFY(std::abs(s.s - (F(x) + F(1))) < 1e-11);
        }
    }

    // y = x²/40 from x = -13 to 29 as one Bézier piece: its vertex (t = 13/42) lies between
    // the samples, yet the panel's maximum and Properties' largest curvature are both the vertex's
    // 1/20 to rounding, at the vertex's place and arc length.
    void anExtremeBetweenSamplesIsFoundExactly()
    {
        const auto y = [](double x) { return x * x / 40.0; };
        const Vec3 p0(-13, y(-13), 0), p3(29, y(29), 0);
        const Vec3 q(8, y(-13) + (-13.0 / 20.0) * 21.0, 0);  // the tangents' meeting point
        CurveSpec spec;
        spec.kind = CurveKind::Bezier;
        spec.points = {p0, p0 + 2.0 / 3.0 * (q - p0), p3 + 2.0 / 3.0 * (q - p3), p3};
        const PiecewiseCurve curve = buildOrFail(spec);
        const CurvatureProfile p = curvatureProfile(curve, 50);
        const ProfileSample& top = p.samples[std::size_t(p.maximum)];
        QVERIFY2(std::abs(top.kappa - 0.05) < 1e-12, qPrintable(QString::number(top.kappa, 'g', 17)));
        QVERIFY(std::abs(top.t - 13.0 / 42.0) < 1e-6);
        const auto G = [](double x) {  // arc length from 0: 10 (u sqrt(1 + u²) + asinh u), u = x/20
            const double u = x / 20.0;
            return 10.0 * (u * std::sqrt(1 + u * u) + std::asinh(u));
        };
        // a flat maximum's place is fixed only to about the square root of rounding: 1e-8 relative
        QVERIFY(std::abs(top.s - (G(0) - G(-13))) < 1e-6);
        // the samples alone are off by more than that
        QVERIFY(std::abs(curvatureExtremes(curve, 17).maxCurvature - 0.05) > 1e-9);
        CurveMeasures measures;
        measures.measure(curve);
        QVERIFY2(std::abs(measures.extremes().maxCurvature - 0.05) < 1e-12,
                 qPrintable(QString::number(measures.extremes().maxCurvature, 'g', 17)));
        // the least curvature, at the far end x = 29
        QVERIFY(std::abs(p.samples[std::size_t(p.minimum)].kappa - 0.05 / std::pow(1 + 29.0 * 29.0 / 400.0, 1.5)) < 1e-12);
    }

    void placesAndLengthsConvertBothWays()
    {
        const PiecewiseCurve curve = parabola();
        const CurvatureProfile p = curvatureProfile(curve, 400);
        for (double s : {0.0, 0.3, 1.0, F(1), 2.0, 2 * F(1)}) {
            const ProfilePlace place = placeAtLength(p, s);
            QVERIFY2(std::abs(lengthAtPlace(p, place.segment, place.t) - s) < 1e-9, qPrintable(QString::number(s)));
            // interpolated between samples 1/64 of a segment apart: near the true place
            QVERIFY(std::abs(arcLength(curve, 0, 0.0, place.segment, place.t) - s) < 1e-4);
        }
        QCOMPARE(lengthAtPlace(p, 1, 0.0), p.joints[0]);
    }

    void aStraightLineHasNoCurvature()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Bezier;
        spec.points = {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(5, 5, 0), Vec3(6, 6, 0)};  // uneven speed along y = x
        const CurvatureProfile p = curvatureProfile(buildOrFail(spec));
        for (const ProfileSample& s : p.samples)
            QVERIFY(std::abs(s.kappa) < 1e-12);
        QVERIFY(std::abs(p.length - 6 * std::sqrt(2.0)) < 1e-12);
    }

    void spaceCurvesCarryTorsion()
    {
        std::mt19937_64 rng(5);
        const PiecewiseCurve curve = buildOrFail(curves::test::randomSpec(rng, CurveKind::Natural, false, 8, 3));
        const CurvatureProfile p = curvatureProfile(curve, 500);
        QVERIFY(p.spatial);
        bool twisted = false;
        for (const ProfileSample& s : p.samples) {
            QCOMPARE(s.kappa, curvature(curve, s.segment, s.t));
            QCOMPARE(s.tau, torsion(curve, s.segment, s.t));
            twisted = twisted || s.tau != 0.0;
        }
        QVERIFY(twisted);
    }
};

QTEST_APPLESS_MAIN(CurvatureProfileTest)
#include "tst_curvature_profile.moc"
