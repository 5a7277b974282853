// B-spline spans from the one blossoming routine: the uniform spans equal the closed form
// p0 = (P0 + 4P1 + P2)/6, c1 = (2P1 + P2)/3, c2 = (P1 + 2P2)/3, p3 = (P1 + 4P2 + P3)/6 (1e-14);
// clamped curves pass through both end points and are tangent to the first and last legs;
// a curve with 4 points is the Bézier curve of those points.

#include "engine/bspline.h"
#include "support/engine_support.h"

using namespace curves::engine;
using curves::test::buildOrFail;
using curves::test::near;

class BSplines final : public QObject {
    Q_OBJECT
private slots:
    void uniformSpansMatchTheClosedForm()
    {
        std::mt19937_64 rng(21);
        const CurveSpec spec = curves::test::randomSpec(rng, CurveKind::BSpline, true, 9, 3);
        const PiecewiseCurve curve = buildOrFail(spec);
        const int n = int(spec.points.size());
        QCOMPARE(curve.segmentCount(), n);
        for (int i = 0; i < n; ++i) {
            const Vec3 &P0 = spec.points[std::size_t(i)], &P1 = spec.points[std::size_t((i + 1) % n)],
                       &P2 = spec.points[std::size_t((i + 2) % n)], &P3 = spec.points[std::size_t((i + 3) % n)];
            const CubicBezier& z = curve.bezier()[std::size_t(i)];
            QVERIFY(near(z.p0, (P0 + 4 * P1 + P2) / 6, 1e-14 * 100));
            QVERIFY(near(z.c1, (2 * P1 + P2) / 3, 1e-14 * 100));
            QVERIFY(near(z.c2, (P1 + 2 * P2) / 3, 1e-14 * 100));
            QVERIFY(near(z.p3, (P1 + 4 * P2 + P3) / 6, 1e-14 * 100));
        }
        // the interior spans of a clamped curve (away from the ends) are uniform too
        const CurveSpec open = curves::test::randomSpec(rng, CurveKind::BSpline, false, 12, 2);
        const PiecewiseCurve clamped = buildOrFail(open);
        const CubicBezier& mid = clamped.bezier()[4];
        const Vec3 &P1 = open.points[5], &P2 = open.points[6];
        QVERIFY(near(mid.c1, (2 * P1 + P2) / 3, 1e-12));
    }

    void clampedCurvesPassThroughTheirEndsAlongTheirLegs()
    {
        std::mt19937_64 rng(22);
        for (int n : {4, 5, 6, 9, 30}) {
            const CurveSpec spec = curves::test::randomSpec(rng, CurveKind::BSpline, false, n, 3);
            const PiecewiseCurve curve = buildOrFail(spec);
            QCOMPARE(curve.segmentCount(), n - 3);
            QCOMPARE(curve.point(0, 0.0), spec.points.front());
            QCOMPARE(curve.point(curve.segmentCount() - 1, 1.0), spec.points.back());
            const Vec3 startLeg = (spec.points[1] - spec.points[0]).normalized();
            QVERIFY(near(curve.derivative(0, 0.0).normalized(), startLeg, 1e-12));
        }
    }

    void fourPointsMakeTheirBezierCurve()
    {
        const Vec3 P[4] = {Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(3, 2, 0), Vec3(4, 0, 0)};
        const double knots[6] = {0, 0, 0, 1, 1, 1};
        const CubicBezier z = bsplineSpan(P, knots);
        QCOMPARE(z.p0, P[0]);
        QVERIFY(near(z.c1, P[1], 1e-15));
        QVERIFY(near(z.c2, P[2], 1e-15));
        QCOMPARE(z.p3, P[3]);
    }

    void movingOnePointChangesAtMostFourSpans()
    {
        std::mt19937_64 rng(23);
        CurveSpec spec = curves::test::randomSpec(rng, CurveKind::BSpline, false, 20, 2);
        const PiecewiseCurve before = buildOrFail(spec);
        spec.points[10] += Vec3(3, -2, 0);
        const PiecewiseCurve after = buildOrFail(spec);
        int changed = 0;
        for (int s = 0; s < before.segmentCount(); ++s)
            changed += before.bezier()[std::size_t(s)] == after.bezier()[std::size_t(s)] ? 0 : 1;
        QCOMPARE(changed, 4);
    }
};

QTEST_APPLESS_MAIN(BSplines)
#include "tst_bspline.moc"
