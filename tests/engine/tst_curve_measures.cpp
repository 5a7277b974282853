// CurveMeasures keeps arc length, bounds and curvature/torsion maxima per segment: after local
// edits that update only the re-solved segments, its totals equal arcLength(), boundingBox() and
// curvatureExtremes() of the whole curve exactly (same segments, same summation order), the
// largest curvature refined between the samples; a changed segment count measures anew.

#include "engine/curve_measures.h"
#include "support/engine_support.h"

#include <QTest>

#include <random>

using namespace curves::engine;

class CurveMeasuresTest final : public QObject {
    Q_OBJECT

private slots:
    void localUpdatesGiveTheWholeCurvesMeasures()
    {
        std::mt19937_64 rng(5);
        std::uniform_real_distribution<double> u(-3.0, 3.0);
        for (CurveKind kind : {CurveKind::CatmullRom, CurveKind::Bezier, CurveKind::BSpline, CurveKind::Natural})
            for (bool closed : {false, true}) {
                CurveSpec spec = curves::test::randomSpec(rng, kind, closed, 40, 3);
                PiecewiseCurve curve = curves::test::buildOrFail(spec);
                CurveMeasures measures;
                measures.measure(curve);
                for (int move = 0; move < 30; ++move) {
                    const int i = std::uniform_int_distribution<int>(0, int(spec.points.size()) - 1)(rng);
                    spec.points[std::size_t(i)] += Vec3(u(rng), u(rng), u(rng));
                    Rebuilt r = PiecewiseCurve::rebuild(std::move(curve), spec, i, i);
                    curve = std::get<PiecewiseCurve>(std::move(r.curve));
                    measures.update(curve, r.resolved);
                    QCOMPARE(measures.length(), arcLength(curve));
                    QCOMPARE(measures.box().min, boundingBox(curve).min);
                    QCOMPARE(measures.box().max, boundingBox(curve).max);
                    const CurvatureExtremes whole = curvatureExtremes(curve, CurveMeasures::extremeSamples);
                    QCOMPARE(measures.extremes().maxTorsion, whole.maxTorsion);
                    // the largest curvature: as measured afresh, no less than the samples' (or
                    // denser samples'), and a curvature the curve has (at most the refined peak of
                    // every segment)
                    CurveMeasures fresh;
                    fresh.measure(curve);
                    QCOMPARE(measures.extremes().maxCurvature, fresh.extremes().maxCurvature);
                    QVERIFY(measures.extremes().maxCurvature >= whole.maxCurvature);
                    QVERIFY(measures.extremes().maxCurvature >= curvatureExtremes(curve, maxExtremeSamples).maxCurvature * (1 - 1e-9));
                    if (move % 10 != 0)
                        continue;  // the upper bound is slow to find
                    double peak = 0.0;
                    for (int segment = 0; segment < curve.segmentCount(); ++segment)
                        for (int k = 0; k < 16; ++k)
                            peak = std::max(peak, std::abs(curvature(curve, segment, curvaturePeak(curve, segment, k / 16.0, (k + 1) / 16.0))));
                    QVERIFY(measures.extremes().maxCurvature <= peak * (1 + 1e-12));
                    QVERIFY(whole.maxTorsion > 0);  // random 3-D walks twist
                }
            }
    }

    void aNewSegmentCountIsMeasuredAnew()
    {
        std::mt19937_64 rng(6);
        const PiecewiseCurve a = curves::test::buildOrFail(curves::test::randomSpec(rng, CurveKind::CatmullRom, false, 10, 2));
        const PiecewiseCurve b = curves::test::buildOrFail(curves::test::randomSpec(rng, CurveKind::CatmullRom, false, 20, 2));
        CurveMeasures measures;
        measures.measure(a);
        measures.update(b, SegmentRange{0, 1});
        QCOMPARE(measures.segmentCount(), b.segmentCount());
        QCOMPARE(measures.length(), arcLength(b));
        measures.clear();
        QVERIFY(measures.box().isEmpty());
        QCOMPARE(measures.length(), 0.0);
    }
};

QTEST_APPLESS_MAIN(CurveMeasuresTest)
#include "tst_curve_measures.moc"
