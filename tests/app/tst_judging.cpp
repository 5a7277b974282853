// Judging a curve in the window (issue 12): Properties reads out how the segments meet — G2 for
// a natural spline, G1 with its largest curvature jump for Catmull-Rom, G0 with the kink's angle
// and where it is for a hand-made Bézier corner — and follows an edit that smooths the corner.

#include "support/gui_support.h"

#include "app/panels/curvature_panel.h"
#include "app/panels/properties_panel.h"
#include "view/joint_marks_item.h"
#include "view/kind_ghosts_item.h"
#include "view/measure_item.h"

#include <QDockWidget>
#include <QLabel>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTest>

#include <cmath>

using namespace curves;
using engine::CurveKind;
using engine::Vec3;

namespace {

QString joints(app::MainWindow& w)
{
    return w.propertiesPanel()->findChild<QLabel*>(QStringLiteral("continuity"))->text();
}

// y = x²/40 for x in [-20, 20] as two exact Bézier pieces (t linear in x), current and fitted.
model::CurveId addParabola(app::MainWindow& w)
{
    const auto id = w.editor().addCurve(CurveKind::Bezier, {{-20, 10, 0}, {-40.0 / 3, 10.0 / 3, 0}, {-20.0 / 3, 0, 0}, {0, 0, 0},
                                                            {20.0 / 3, 0, 0}, {40.0 / 3, 10.0 / 3, 0}, {20, 10, 0}});
    w.selection().setCurrentCurve(id);
    QTest::keySequence(&w, test::action(w, "actionZoomToFit")->shortcut());
    return id;
}

}  // namespace

class JudgingTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void propertiesSayHowTheSegmentsMeet()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto natural = w->editor().addCurve(CurveKind::Natural, {{0, 0, 0}, {10, 8, 0}, {20, -3, 0}, {30, 5, 0}});
        w->selection().setCurrentCurve(natural);
        QCOMPARE(joints(*w), QStringLiteral("G2 at 2"));
        const auto catmull = w->editor().addCurve(CurveKind::CatmullRom, {{0, 0, 0}, {10, 8, 0}, {12, -3, 0}, {30, 5, 0}, {31, 0, 0}});
        w->selection().setCurrentCurve(catmull);
        QVERIFY2(joints(*w).startsWith(QStringLiteral("G1 at ")) && joints(*w).contains(QStringLiteral("curvature jumps up to")),
                 qPrintable(joints(*w)));
        // a corner: the handles at the middle anchor at right angles
        const auto corner = w->editor().addCurve(
            CurveKind::Bezier, {{0, 0, 0}, {3, 4, 0}, {9, 0, 0}, {10, 0, 0}, {10, 2, 0}, {17, -5, 0}, {20, 0, 0}});
        w->selection().setCurrentCurve(corner);
        QCOMPARE(joints(*w), QStringLiteral("G0 at 1 (a kink of up to 90.00° between segments 0 and 1)"));
        // the handle moved onto the line: the kink is gone, at once
        w->editor().setPointCoordinates(corner, 4, Vec3(12, 0, 0));
        QVERIFY2(joints(*w).startsWith(QStringLiteral("G1 at 1")), qPrintable(joints(*w)));
        const auto single = w->editor().addCurve(CurveKind::Bezier, {{0, 0, 0}, {3, 4, 0}, {9, 0, 0}, {10, 0, 0}});
        w->selection().setCurrentCurve(single);
        QCOMPARE(joints(*w), QStringLiteral("none (one segment)"));
        test::closeWindow(w);
    }

    // View > Continuity at Joints (J): a mark at each joint of the current curve in its colour,
    // in every view, following edits; none while it is off.
    void theCanvasMarksTheJoints()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto corner = w->editor().addCurve(
            CurveKind::Bezier, {{0, 0, 0}, {3, 4, 0}, {9, 0, 0}, {10, 0, 0}, {10, 2, 0}, {17, -5, 0}, {20, 0, 0}});
        w->selection().setCurrentCurve(corner);
        const view::JointMarksItem& marks = w->scene()->jointMarks();
        QVERIFY(marks.marks().empty());  // off: nothing measured
        QTest::keySequence(w.get(), test::action(*w, "actionContinuity")->shortcut());
        QVERIFY(test::action(*w, "actionContinuity")->isChecked());
        QCOMPARE(marks.marks().size(), std::size_t(1));
        QCOMPARE(marks.marks()[0].at, QPointF(10, 0));
        QCOMPARE(marks.marks()[0].level, engine::Joint::Level::G0);
        QVERIFY(marks.isVisible());
        // a dragged anchor takes its mark along
        const QPoint from = test::toViewport(*w, {10, 0, 0});
        test::drag(w->canvas()->viewport(), from, from + QPoint(15, -10));
        const Vec3 anchor = w->document().curve(corner)->spec.points[3];
        QVERIFY(anchor != Vec3(10, 0, 0));
        QCOMPARE(marks.marks()[0].at, w->scene()->projection().toScene(anchor));
        // the handles typed onto one line through it: yellow
        w->editor().setPointCoordinates(corner, 2, anchor + Vec3(-1, 0, 0));
        w->editor().setPointCoordinates(corner, 4, anchor + Vec3(2, 0, 0));
        QCOMPARE(marks.marks()[0].level, engine::Joint::Level::G1);
        // a natural spline: green everywhere, and the other views mark it too
        const auto natural = w->editor().addCurve(CurveKind::Natural, {{0, 0, 0}, {10, 8, 0}, {20, -3, 0}, {30, 5, 0}});
        w->selection().setCurrentCurve(natural);
        QCOMPARE(marks.marks().size(), std::size_t(2));
        for (const auto& m : marks.marks()) {
            QCOMPARE(m.level, engine::Joint::Level::G2);
            QVERIFY(marks.boundingRect().contains(m.at));  // every ring is inside what gets painted
        }
        test::action(*w, "actionFourViews")->trigger();
        auto* front = w->findChild<view::CurveView*>(QStringLiteral("frontCanvas"));
        QCOMPARE(static_cast<view::CurveScene*>(front->scene())->jointMarks().marks().size(), std::size_t(2));
        test::action(*w, "actionContinuity")->trigger();
        QVERIFY(!marks.isVisible() && marks.marks().empty());
        test::closeWindow(w);
    }

    // View > Compare Kinds (K): the current curve's points under the other kinds, in every
    // view, following an edit; none while off.
    void compareKindsDrawsGhosts()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::CatmullRom, {{0, 0, 0}, {10, 30, 0}, {20, -10, 0}, {40, 20, 0}, {50, 0, 0}});
        w->selection().setCurrentCurve(id);
        const view::KindGhostsItem& ghosts = w->scene()->kindGhosts();
        QVERIFY(ghosts.ghosts().empty());
        QTest::keySequence(w.get(), test::action(*w, "actionCompareKinds")->shortcut());
        QVERIFY(ghosts.isVisible());
        QStringList labels;
        for (const auto& g : ghosts.ghosts())
            labels << g.label;
        QCOMPARE(labels, (QStringList{QStringLiteral("natural, centripetal"), QStringLiteral("cardinal, tension 0.5"), QStringLiteral("Hobby"),
                                       QStringLiteral("polynomial")}));
        // the ghosts pass through the moved point
        w->editor().setPointCoordinates(id, 1, Vec3(10, 40, 0));
        const QPointF moved = w->scene()->projection().toScene(Vec3(10, 40, 0));
        for (const auto& g : ghosts.ghosts()) {
            bool through = false;
            for (int e = 0; e < g.path.elementCount(); ++e)
                through = through || QLineF(QPointF(g.path.elementAt(e)), moved).length() < 1e-9;
            QVERIFY2(through, qPrintable(g.label));
        }
        QTest::keySequence(w.get(), test::action(*w, "actionCompareKinds")->shortcut());
        QVERIFY(ghosts.ghosts().empty() && !ghosts.isVisible());
        test::closeWindow(w);
    }

    // The Measure tool (M) on y = x²/40 drawn as Bézier pieces: at the vertex the radius of
    // curvature is 20; from there to (20, 10) the distance, angle and arc length are the closed
    // forms; the read-out stays until Esc.
    void measureDistanceArcAndRadius()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        addParabola(*w);
        QTest::keySequence(w.get(), test::action(*w, "actionMeasureTool")->shortcut());
        QCOMPARE(w->scene()->tool(), view::CurveScene::Tool::Measure);
        QTest::mouseClick(w->canvas()->viewport(), Qt::LeftButton, {}, test::toViewport(*w, {0, 0, 0}));
        QTest::mouseMove(w->canvas()->viewport(), test::toViewport(*w, {10, 5, 0}));
        QVERIFY(w->scene()->measureItem().isVisible() && !w->scene()->measureItem().readout().complete);
        QTest::qWait(400);  // not a double-click
        QTest::mouseClick(w->canvas()->viewport(), Qt::LeftButton, {}, test::toViewport(*w, {20, 10, 0}));
        const auto& m = w->scene()->lastMeasurement();
        QVERIFY(m);
        QVERIFY(std::abs(m->distance - std::sqrt(500.0)) < 1e-9);
        QVERIFY(std::abs(m->angleDegrees - std::atan2(10.0, 20.0) * 180.0 / M_PI) < 1e-9);
        QVERIFY(m->radius && std::abs(*m->radius - 20.0) < 1e-9);
        QVERIFY(m->arcLength && std::abs(*m->arcLength - 10.0 * (std::sqrt(2.0) + std::asinh(1.0))) < 1e-9);
        QVERIFY(w->scene()->measureItem().readout().complete);
        QVERIFY(!w->scene()->measureItem().readout().circle.isEmpty());
        QVERIFY2(w->statusBar()->currentMessage().contains(QStringLiteral("distance 22.36068 mm")), qPrintable(w->statusBar()->currentMessage()));
        QTest::keyClick(w->canvas()->viewport(), Qt::Key_Escape);
        QVERIFY(!w->scene()->measureItem().isVisible() && !w->scene()->lastMeasurement());
        // the document was not touched
        QCOMPARE(w->document().undoStack().count(), 1);
        test::closeWindow(w);
    }

    // The Curvature panel (Ctrl+Shift+G): curvature of y = x²/40 against arc length, its maximum
    // 1/20 at the vertex; the graph's cursor and a marker on the canvas follow each other.
    void curvaturePanelLinkedWithTheCanvas()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = addParabola(*w);
        QAction* show = test::action(*w, "actionCurvatureGraph");
        if (show->isChecked()) {  // the last window's layout showed it: hide it first
            show->trigger();
            QTRY_VERIFY(!show->isChecked());
        }
        QVERIFY(w->curvaturePanel()->profile().samples.empty());  // hidden: nothing measured
        QTest::keySequence(w.get(), test::action(*w, "actionCurvatureGraph")->shortcut());
        QTRY_VERIFY(show->isChecked());
        QVERIFY(!w->curvatureDock()->visibleRegion().isEmpty());  // in front, not behind a tab
        app::CurvaturePanel& panel = *w->curvaturePanel();
        QTRY_VERIFY(!panel.profile().samples.empty());
        const auto& top = panel.profile().samples[std::size_t(panel.profile().maximum)];
        QVERIFY(std::abs(top.kappa - 0.05) < 1e-12);
        QVERIFY2(panel.readout().contains(QStringLiteral("to 0.05 /mm")), qPrintable(panel.readout()));
        // the graph hovered at the vertex's arc length: the canvas marks the vertex
        app::CurvatureGraph& graph = *panel.graph();
        const double half = panel.profile().joints.at(0);
        QTest::mouseMove(&graph, QPoint(int(std::lround(graph.xAt(half))), graph.height() / 2));
        const auto marker = w->scene()->cursorMarker();
        QVERIFY(marker);
        QVERIFY2(QLineF(*marker, QPointF(0, 0)).length() < 0.2, qPrintable(QStringLiteral("%1 %2").arg(marker->x()).arg(marker->y())));
        // the canvas hovered near the curve: the graph's cursor goes to that place's arc length
        const engine::PiecewiseCurve& curve = *w->document().solved(id);
        const Vec3 onCurve = curve.point(1, 0.5);
        QTest::mouseMove(w->canvas()->viewport(), test::toViewport(*w, onCurve));
        QVERIFY(graph.cursorLength());
        QVERIFY2(std::abs(*graph.cursorLength() - engine::arcLength(curve, 0, 0.0, 1, 0.5)) < 0.05,
                 qPrintable(QString::number(*graph.cursorLength())));
        // an edit: the graph follows
        w->editor().setPointCoordinates(id, 2, Vec3(-5, 0, 0));
        QTRY_VERIFY(std::abs(panel.profile().samples[std::size_t(panel.profile().maximum)].kappa - 0.05) > 1e-6);
        test::closeWindow(w);
    }
};

QTEST_MAIN(JudgingTest)
#include "tst_judging.moc"
