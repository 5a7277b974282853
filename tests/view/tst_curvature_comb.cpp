// The curvature comb: needles a few pixels apart on screen at every zoom, from a segment of
// hundreds of pixels to several segments in a pixel; the envelope joins their tips, from the
// previous segment's end to the last needle.

#include "support/model_support.h"
#include "view/curvature_comb.h"

#include <QTest>

#include <cmath>

using namespace curves;
using engine::CurveKind;
using engine::Vec3;

class CurvatureCombTest final : public QObject {
    Q_OBJECT

private slots:
    void needlesAreAFewPixelsApartAtEveryZoom()
    {
        std::vector<Vec3> arc;  // a gentle arc, 100 points: along it, distances are chords
        for (int i = 0; i < 100; ++i)
            arc.push_back(Vec3(100 * std::cos(i * 0.03), 100 * std::sin(i * 0.03), 0));
        const engine::PiecewiseCurve curve =
            std::get<engine::PiecewiseCurve>(engine::PiecewiseCurve::build(curves::test::makeCurve(CurveKind::CatmullRom, arc).spec));
        for (double pixel : {0.005, 0.05, 0.5, 2.0}) {  // from a segment of 600 pixels to a pixel of 0.7 segments
            const view::CombRun run = view::sampleComb(curve, 0, curve.segmentCount(), pixel);
            QVERIFY(run.needles.size() >= 2);
            std::vector<double> gaps;
            for (std::size_t i = 1; i < run.needles.size(); ++i) {
                const QPointF d = run.needles[i].base - run.needles[i - 1].base;
                if (std::hypot(d.x(), d.y()) > 0.0)  // both sides of a joint share a base
                    gaps.push_back(std::hypot(d.x(), d.y()) / pixel);
            }
            std::sort(gaps.begin(), gaps.end());
            const double median = gaps[gaps.size() / 2];
            QVERIFY2(median >= 0.5 * view::combSpacingPixels && median <= 2.0 * view::combSpacingPixels,
                     qPrintable(QStringLiteral("pixel %1: needles %2 pixels apart").arg(pixel).arg(median)));
        }
        // the envelope joins the tips, from the previous segment's end to the last needle
        const view::CombRun run = view::sampleComb(curve, 64, 20, 0.05);
        QCOMPARE(run.lead.size(), std::size_t(1));
        const QPainterPath path = view::combPath(run, 2.0);
        QCOMPARE(QPointF(path.elementAt(path.elementCount() - 1)), run.needles.back().tip(2.0));
        for (const view::CombNeedle& n : run.needles)
            QVERIFY(path.controlPointRect().adjusted(-1e-9, -1e-9, 1e-9, 1e-9).contains(n.tip(2.0)));
    }
};

QTEST_APPLESS_MAIN(CurvatureCombTest)
#include "tst_curvature_comb.moc"
