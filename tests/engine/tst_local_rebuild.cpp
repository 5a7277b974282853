// Local edits stay local: after moving points of a local-kind curve, rebuild() gives exactly the
// curve a full build() gives (bit for bit), touching only segmentsShapedBy() the moved points;
// the segments it reports are exactly those that change (i-2..i+1 for Catmull-Rom, i-1..i for
// Hermite, i-3..i for B-splines, one or two for Bézier). A short global curve is solved whole
// (longer ones re-solve a window: tst_global_window), and a move that makes the spec invalid is
// refused with validate()'s message.

#include "engine/validate.h"
#include "support/engine_support.h"

using namespace curves::engine;
using curves::test::buildOrFail;

namespace {

constexpr CurveKind localKinds[] = {CurveKind::Hermite, CurveKind::CatmullRom, CurveKind::Cardinal,
                                    CurveKind::Bezier, CurveKind::BSpline};

bool inRange(const SegmentRange& r, int segment, int segments)
{
    for (int k = 0; k < r.count; ++k)
        if ((r.first + k) % segments == segment)
            return true;
    return false;
}

int expectedReach(CurveKind kind, int index)
{
    switch (kind) {
    case CurveKind::Hermite: return 2;
    case CurveKind::CatmullRom:
    case CurveKind::Cardinal: return 4;
    case CurveKind::Bezier: return index % 3 == 0 ? 2 : 1;
    default: return 4;
    }
}

}  // namespace

class LocalRebuild final : public QObject {
    Q_OBJECT
private slots:
    void rebuildEqualsAFullBuildAndTouchesOnlyShapedSegments()
    {
        std::mt19937_64 rng(41);
        std::uniform_real_distribution<double> u(-3, 3);
        for (CurveKind kind : localKinds)
            for (bool closed : {false, true})
                for (int dim : {2, 3}) {
                    CurveSpec spec = curves::test::randomSpec(rng, kind, closed, 31, dim);
                    if (kind == CurveKind::CatmullRom)
                        spec.parameterization = Parameterization::Centripetal;
                    PiecewiseCurve curve = buildOrFail(spec);
                    const int n = int(spec.points.size());
                    for (int move = 0; move < 40; ++move) {
                        const int first = std::uniform_int_distribution<int>(0, n - 1)(rng);
                        const int last = std::min(n - 1, first + (move % 4 == 0 ? 2 : 0));
                        const PiecewiseCurve before = curve;
                        for (int i = first; i <= last; ++i) {
                            spec.points[std::size_t(i)] += Vec3(u(rng), u(rng), dim == 3 ? u(rng) : 0);
                            if (kind == CurveKind::Hermite)
                                spec.tangents[std::size_t(i)] += Vec3(u(rng), 0, 0);
                        }
                        Rebuilt r = PiecewiseCurve::rebuild(std::move(curve), spec, first, last);
                        QVERIFY(std::holds_alternative<PiecewiseCurve>(r.curve));
                        curve = std::get<PiecewiseCurve>(std::move(r.curve));
                        QCOMPARE(r.resolved, segmentsShapedBy(spec, first, last));  // says what it re-solved
                        const PiecewiseCurve full = buildOrFail(spec);
                        QVERIFY2(curve.bezier() == full.bezier(), kindName(kind).data());
                        const SegmentRange shaped = segmentsShapedBy(spec, first, last);
                        int changed = 0;
                        for (int s = 0; s < curve.segmentCount(); ++s)
                            if (!(before.bezier()[std::size_t(s)] == curve.bezier()[std::size_t(s)])) {
                                QVERIFY2(inRange(shaped, s, curve.segmentCount()), qPrintable(QString("%1: segment %2 changed").arg(kindName(kind).data()).arg(s)));
                                ++changed;
                            }
                        if (first == last && closed && n > 8 && kind != CurveKind::BSpline)
                            QCOMPARE(changed, expectedReach(kind, first));
                    }
                }
    }

    void shapedRangeOfOnePoint()
    {
        std::mt19937_64 rng(42);
        const CurveSpec cr = curves::test::randomSpec(rng, CurveKind::CatmullRom, false, 10, 2);
        QCOMPARE(segmentsShapedBy(cr, 5, 5), (SegmentRange{3, 4}));
        QCOMPARE(segmentsShapedBy(cr, 0, 0), (SegmentRange{0, 2}));
        QCOMPARE(segmentsShapedBy(cr, 9, 9), (SegmentRange{7, 2}));
        CurveSpec closed = cr;
        closed.closed = true;
        QCOMPARE(segmentsShapedBy(closed, 0, 0), (SegmentRange{8, 4}));
        QCOMPARE(segmentsShapedBy(closed, 0, 9), (SegmentRange{8, 10}));
        const CurveSpec bezier = curves::test::randomSpec(rng, CurveKind::Bezier, false, 10, 2);
        QCOMPARE(segmentsShapedBy(bezier, 3, 3), (SegmentRange{0, 2}));
        QCOMPARE(segmentsShapedBy(bezier, 4, 4), (SegmentRange{1, 1}));
    }

    void anInvalidMoveIsRefusedWithTheValidationMessage()
    {
        std::mt19937_64 rng(43);
        CurveSpec spec = curves::test::randomSpec(rng, CurveKind::CatmullRom, false, 8, 2);
        spec.parameterization = Parameterization::Chordal;
        PiecewiseCurve curve = buildOrFail(spec);
        spec.points[4] = spec.points[3];
        const Rebuilt r = PiecewiseCurve::rebuild(curve, spec, 4, 4);
        QVERIFY(std::holds_alternative<SpecError>(r.curve));
        QCOMPARE(std::get<SpecError>(r.curve), *validate(spec));
        spec.points[4] = Vec3(1, std::numeric_limits<double>::quiet_NaN(), 0);
        QVERIFY(std::holds_alternative<SpecError>(PiecewiseCurve::rebuild(curve, spec, 4, 4).curve));
    }

    void aShortGlobalCurveIsSolvedWhole()
    {
        std::mt19937_64 rng(44);
        CurveSpec spec = curves::test::randomSpec(rng, CurveKind::Natural, false, 20, 2);
        PiecewiseCurve curve = buildOrFail(spec);
        spec.points[3] += Vec3(1, 1, 0);
        const Rebuilt r = PiecewiseCurve::rebuild(curve, spec, 3, 3);
        QVERIFY(std::holds_alternative<PiecewiseCurve>(r.curve));
        QVERIFY(std::get<PiecewiseCurve>(r.curve).bezier() == buildOrFail(spec).bezier());
        QCOMPARE(r.resolved, (SegmentRange{0, curve.segmentCount()}));
        // and the global kind really is global: every segment moved
        for (int s = 0; s < curve.segmentCount(); ++s)
            QVERIFY(!(curve.bezier()[std::size_t(s)] == std::get<PiecewiseCurve>(r.curve).bezier()[std::size_t(s)]));
    }
};

QTEST_APPLESS_MAIN(LocalRebuild)
#include "tst_local_rebuild.moc"
