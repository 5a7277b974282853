// The Curvature panel's profile: on y = x² the curvature peaks at the vertex with 2 and falls to
// 2 / 5^(3/2) at x = ±1, the arc lengths are the closed form's, a straight Bézier with uneven
// speed has none, places and lengths convert both ways, and a space curve carries its torsion.

#include "engine/analysis.h"
#include "engine/curvature_profile.h"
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
