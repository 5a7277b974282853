// Compare Kinds: a Catmull-Rom curve through a graph's points is shown as natural, cardinal and
// polynomial ghosts through the same points; a Bézier curve's ghosts pass through its anchors;
// a closed or non-graph curve gets no polynomial; a curve's own kind is not its own ghost.

#include "engine/kind_comparison.h"
#include "engine/piecewise_curve.h"

#include <QTest>

#include <algorithm>
#include <variant>

using namespace curves::engine;

namespace {

bool has(const std::vector<KindGhost>& ghosts, CurveKind kind)
{
    return std::any_of(ghosts.begin(), ghosts.end(), [kind](const KindGhost& g) { return g.kind == kind; });
}

}  // namespace

class KindComparisonTest final : public QObject {
    Q_OBJECT

private slots:
    void otherKindsThroughTheSamePoints()
    {
        CurveSpec spec;
        spec.kind = CurveKind::CatmullRom;
        spec.parameterization = Parameterization::Centripetal;
        spec.points = {Vec3(0, 0, 0), Vec3(1, 3, 0), Vec3(2, -1, 0), Vec3(4, 2, 0), Vec3(5, 0, 0)};
        const auto ghosts = comparedKinds(spec);
        QVERIFY(has(ghosts, CurveKind::Natural) && has(ghosts, CurveKind::Cardinal) && has(ghosts, CurveKind::Polynomial));
        QVERIFY(!has(ghosts, CurveKind::CatmullRom));
        for (const KindGhost& g : ghosts) {
            const auto curve = std::get<PiecewiseCurve>(PiecewiseCurve::build(g.spec));
            for (int i = 0; i + 1 < int(spec.points.size()); ++i)  // through every point
                QVERIFY2((curve.point(i, 0.0) - spec.points[std::size_t(i)]).norm() < 1e-9, g.label.c_str());
        }
        const auto cardinal = std::find_if(ghosts.begin(), ghosts.end(), [](const KindGhost& g) { return g.kind == CurveKind::Cardinal; });
        QCOMPARE(cardinal->spec.tension, 0.5);
        QCOMPARE(cardinal->label, std::string("cardinal, tension 0.5"));
    }

    void bezierAnchorsAndClosedCurves()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Bezier;
        spec.points = {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 1, 0), Vec3(3, 0, 0), Vec3(4, -1, 0), Vec3(5, -1, 0), Vec3(6, 0, 0)};
        QCOMPARE(shapingPoints(spec), (std::vector<Vec3>{Vec3(0, 0, 0), Vec3(3, 0, 0), Vec3(6, 0, 0)}));
        QVERIFY(has(comparedKinds(spec), CurveKind::Polynomial));
        spec.kind = CurveKind::Natural;
        spec.closed = true;
        spec.points = {Vec3(0, 0, 0), Vec3(4, 0, 0), Vec3(4, 4, 0), Vec3(0, 4, 0)};
        const auto ghosts = comparedKinds(spec);
        QVERIFY(!has(ghosts, CurveKind::Polynomial) && !has(ghosts, CurveKind::Natural));
        for (const KindGhost& g : ghosts)
            QVERIFY(g.spec.closed);
    }
};

QTEST_APPLESS_MAIN(KindComparisonTest)
#include "tst_kind_comparison.moc"
