// Sampling: forEachSample visits every segment in order at t = k / (n - 1) and gives exactly
// (bit for bit) what point() gives; point() is exact at both ends of every segment, so a joint
// sampled as t = 1 of one segment and t = 0 of the next is the same point; and the Horner
// evaluation agrees with the Bernstein form to 1e-14 relative.

#include "support/engine_support.h"

using namespace curves::engine;
using curves::test::buildOrFail;

class Sampling final : public QObject {
    Q_OBJECT
private slots:
    void samplesEqualPointExactlyForEveryKind()
    {
        std::mt19937_64 rng(51);
        for (CurveKind kind : allCurveKinds)
            for (bool closed : {false, true})
                for (int perSegment : {2, 3, 16, 17}) {
                    const CurveSpec spec = curves::test::randomSpec(rng, kind, closed, kind == CurveKind::Polynomial ? 8 : 20, 3);
                    const PiecewiseCurve curve = buildOrFail(spec);
                    int visits = 0, expectedSegment = 0, k = 0;
                    curve.forEachSample(perSegment, [&](int segment, double t, const Vec3& p) {
                        if (segment != expectedSegment) {
                            QCOMPARE(k, perSegment);
                            expectedSegment = segment;
                            k = 0;
                        }
                        QCOMPARE(t, double(k) / double(perSegment - 1));
                        QCOMPARE(p, curve.point(segment, t));
                        ++k;
                        ++visits;
                    });
                    QCOMPARE(visits, curve.segmentCount() * perSegment);
                }
    }

    void segmentEndsAreExact()
    {
        std::mt19937_64 rng(52);
        for (CurveKind kind : allCurveKinds) {
            const CurveSpec spec = curves::test::randomSpec(rng, kind, false, kind == CurveKind::Polynomial ? 6 : 20, 2);
            const PiecewiseCurve curve = buildOrFail(spec);
            for (int s = 0; s + 1 < curve.segmentCount(); ++s)
                QCOMPARE(curve.point(s, 1.0), curve.point(s + 1, 0.0));
            for (const CubicBezier& z : curve.bezier()) {
                QCOMPARE(z.point(0.0), z.p0);
                QCOMPARE(z.point(1.0), z.p3);
            }
        }
    }

    void hornerAgreesWithTheBernsteinForm()
    {
        const CubicBezier z{Vec3(-120.5, 40.25, 3), Vec3(10, 300, -7), Vec3(250, -80, 1), Vec3(400, 20.5, 9)};
        for (int k = 0; k <= 1000; ++k) {
            const double t = k / 1000.0, s = 1 - t;
            const Vec3 bernstein = s * s * s * z.p0 + 3 * s * s * t * z.c1 + 3 * s * t * t * z.c2 + t * t * t * z.p3;
            QVERIFY((z.point(t) - bernstein).norm() <= 1e-14 * 500);
        }
    }
};

QTEST_APPLESS_MAIN(Sampling)
#include "tst_sampling.moc"
