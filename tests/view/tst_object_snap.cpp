// Object snapping: near the cursor a curve's point, an open curve's end, two curves' crossing,
// a segment's arc-length midpoint and the nearest point of a curve, in that order of preference;
// the points being dragged and their curve are no targets; nothing beyond the radius.

#include "model/editor.h"
#include "view/object_snap.h"

#include <QTest>

using namespace curves;
using engine::CurveKind;
using engine::Vec3;
using view::SnapTarget;
using Kind = SnapTarget::Kind;

namespace {

// Straight Bézier segments (controls at thirds) through the given anchors.
std::vector<Vec3> straight(std::initializer_list<Vec3> anchors)
{
    std::vector<Vec3> points;
    Vec3 previous;
    bool first = true;
    for (const Vec3& a : anchors) {
        if (!first) {
            points.push_back(previous + (a - previous) / 3.0);
            points.push_back(previous + 2.0 * (a - previous) / 3.0);
        }
        points.push_back(a);
        previous = a;
        first = false;
    }
    return points;
}

}  // namespace

class ObjectSnapTest final : public QObject {
    Q_OBJECT

private:
    model::Document doc;
    model::Editor editor{doc};
    const view::Projection top{view::Plane::Top};
    model::CurveId across, up;

    std::optional<SnapTarget> at(double x, double y, double radius = 0.5, const view::SnapExclusion& not_ = {})
    {
        return view::findObjectSnap(doc, top, top.toScene(Vec3(x, y, 0)), radius, not_);
    }

private slots:
    void init()
    {
        doc.reset({});
        across = editor.addCurve(CurveKind::Bezier, straight({Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 10, 0)}));
        up = editor.addCurve(CurveKind::Bezier, straight({Vec3(4, -5, 0), Vec3(4, 5, 0)}));
    }

    void eachKindWhereItIs()
    {
        auto s = at(0.2, 0.1);
        QVERIFY(s && s->kind == Kind::End);
        QCOMPARE(s->point, Vec3(0, 0, 0));
        s = at(9.8, 0.3);
        QVERIFY(s && s->kind == Kind::Point);
        QCOMPARE(s->point, Vec3(10, 0, 0));
        s = at(4.2, 0.2);  // the vertical line crosses y = 0 at x = 4
        QVERIFY(s && s->kind == Kind::Intersection);
        QVERIFY((s->point - Vec3(4, 0, 0)).norm() < 1e-12);
        s = at(10.3, 5.1);  // halfway up the second segment
        QVERIFY(s && s->kind == Kind::Middle);
        QVERIFY((s->point - Vec3(10, 5, 0)).norm() < 1e-9);
        s = at(7.0, 0.3);
        QVERIFY(s && s->kind == Kind::Nearest);
        QVERIFY((s->point - Vec3(7, 0, 0)).norm() < 1e-12);
        QVERIFY(!at(7.0, 3.0));  // farther than the radius from everything
        QCOMPARE(s->scene, top.toScene(s->point));
    }

    void theDraggedPointsAndTheirCurveAreNoTargets()
    {
        // dragging the vertical line's lower end near the first curve's start
        const view::SnapExclusion dragging{up, {0}};
        auto s = at(4.1, -4.9, 0.5, dragging);
        QVERIFY(!s);  // its own end is left out, and its own line too
        s = at(0.1, 0.1, 0.5, dragging);
        QVERIFY(s && s->kind == Kind::End && s->point == Vec3(0, 0, 0));
        s = at(4.1, 0.1, 0.5, dragging);  // no crossing with the line being dragged
        QVERIFY(s && s->kind == Kind::Nearest);
        // hidden curves are no targets either
        editor.setVisible(across, false);
        QVERIFY(!at(0.1, 0.1));
    }
};

QTEST_GUILESS_MAIN(ObjectSnapTest)
#include "tst_object_snap.moc"
