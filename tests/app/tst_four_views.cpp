// Four Views and the 3-D view (View menu, Ctrl+4 and Ctrl+5): every pane shows the drawing and
// fits it, a drag in one pane moves the point in all, the selection is shared, zoom acts on the
// pane clicked last; in the 3-D view an orbit changes nothing in the document, a drag moves a
// point in the plane facing the viewer (and keeps it under the cursor), Escape puts it back, a
// graph stays in z = 0; the arrangement survives closing and reopening the window.

#include "support/gui_support.h"

#include "engine/view_orientation.h"
#include "view/space_view.h"
#include "view/view_area.h"

#include <QSettings>
#include <QStatusBar>
#include <QSplitter>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QToolButton>

#include <numbers>

using namespace curves;
using curves::test::action;
using engine::CurveKind;
using engine::Vec3;

namespace {

view::CurveView* pane(app::MainWindow& w, const char* name)
{
    return name == std::string_view("canvas") ? w.canvas() : w.findChild<view::CurveView*>(QLatin1String(name));
}

QPoint inPane(view::CurveView* canvas, const Vec3& p)
{
    return canvas->mapFromScene(static_cast<view::CurveScene*>(canvas->scene())->projection().toScene(p));
}

model::CurveId addSpaceCurve(app::MainWindow& w)
{
    model::CurveData c;
    c.name = QStringLiteral("space");
    c.spec.kind = CurveKind::CatmullRom;
    c.spec.dimension = 3;
    c.spec.points = {{0, 0, 0}, {30, 10, 20}, {60, -10, 35}, {90, 5, 10}};
    const model::CurveId id = w.editor().addCurve(std::move(c));
    w.selection().setCurrentCurve(id);
    return id;
}

QPoint at(const view::SpaceView* space, const Vec3& p)
{
    return space->toWidget(p).value_or(QPointF(-1, -1)).toPoint();
}

}  // namespace

class FourViewsTest : public QObject {
    Q_OBJECT

    QTemporaryDir m_settings;

private slots:
    void initTestCase()
    {
        QStandardPaths::setTestModeEnabled(true);
        QSettings::setPath(QSettings::NativeFormat, QSettings::UserScope, m_settings.path());
    }

    void fourViewsShowsEveryPaneFittingTheDrawing()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        addSpaceCurve(*w);
        QTest::keySequence(w.get(), action(*w, "actionFourViews")->shortcut());
        QCOMPARE(w->viewArea()->shown(), view::ViewArea::Shown::Four);
        QVERIFY(action(*w, "actionFourViews")->isChecked());
        QTest::qWait(20);
        for (const char* name : {"canvas", "frontCanvas", "rightCanvas"}) {
            view::CurveView* canvas = pane(*w, name);
            QVERIFY2(canvas && canvas->isVisible(), name);
            const auto* scene = static_cast<view::CurveScene*>(canvas->scene());
            const QRect seen = canvas->mapFromScene(scene->drawingRect()).boundingRect();
            QVERIFY2(canvas->viewport()->rect().contains(seen), name);
            // fitted: the drawing fills the pane one way or the other, but for the 5% margins
            const double filled = std::max(double(seen.width()) / canvas->viewport()->width(), double(seen.height()) / canvas->viewport()->height());
            QVERIFY2(filled > 0.85, qPrintable(QStringLiteral("%1: %2").arg(QLatin1String(name)).arg(filled)));
        }
        view::SpaceView* space = w->viewArea()->spaceView();
        QVERIFY(space && space->isVisible());
        for (const Vec3& p : w->document().curve(w->selection().currentCurve())->spec.points)
            QVERIFY(space->rect().contains(at(space, p)));
        // each side view shows its plane
        QCOMPARE(static_cast<view::CurveScene*>(pane(*w, "frontCanvas")->scene())->projection().plane, view::Plane::Front);
        QCOMPARE(static_cast<view::CurveScene*>(pane(*w, "rightCanvas")->scene())->projection().plane, view::Plane::Right);
        test::closeWindow(w);
    }

    void aDragInOnePaneMovesThePointInAll()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = addSpaceCurve(*w);
        action(*w, "actionFourViews")->trigger();
        QTest::qWait(20);
        view::CurveView* front = pane(*w, "frontCanvas");
        const Vec3 before = w->document().curve(id)->spec.points[2];
        const QPoint from = inPane(front, before);
        test::drag(front->viewport(), from, from + QPoint(-25, 20));
        const Vec3 after = w->document().curve(id)->spec.points[2];
        QCOMPARE(after.y(), before.y());  // the front view keeps y
        QVERIFY(after.x() < before.x() && after.z() < before.z());
        QCOMPARE(w->selection().points(), std::vector<int>{2});
        // the other panes draw the point where it now is: their handles are there
        for (const char* name : {"canvas", "rightCanvas"}) {
            view::CurveView* canvas = pane(*w, name);
            const auto* scene = static_cast<view::CurveScene*>(canvas->scene());
            const auto handle = scene->handleAt(scene->projection().toScene(after));
            QVERIFY2(handle && handle->index == 2, name);
        }
        view::SpaceView* space = w->viewArea()->spaceView();
        const QPoint moved = at(space, after);
        test::send(space, QEvent::MouseButtonPress, moved, Qt::LeftButton, Qt::LeftButton);
        test::send(space, QEvent::MouseButtonRelease, moved, Qt::LeftButton, Qt::NoButton);
        QCOMPARE(w->selection().points(), std::vector<int>{2});  // the 3-D view finds it there too
        test::closeWindow(w);
    }

    void theSelectionIsSharedAndZoomActsOnTheActivePane()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = addSpaceCurve(*w);
        action(*w, "actionFourViews")->trigger();
        QTest::qWait(20);
        view::SpaceView* space = w->viewArea()->spaceView();
        const Vec3 p = w->document().curve(id)->spec.points[1];
        test::send(space, QEvent::MouseButtonPress, at(space, p), Qt::LeftButton, Qt::LeftButton);
        test::send(space, QEvent::MouseButtonRelease, at(space, p), Qt::LeftButton, Qt::NoButton);
        QCOMPARE(w->selection().points(), std::vector<int>{1});
        QCOMPARE(w->viewArea()->activeSpaceView(), space);
        QCOMPARE(w->shownView(), engine::StandardView::Iso);
        // with the Add tool a click in the 3-D view adds nothing and says where points are added
        action(*w, "actionAddTool")->trigger();
        const int points = int(w->document().curve(id)->spec.points.size());
        const QPoint empty(space->width() - 30, 30);
        test::send(space, QEvent::MouseButtonPress, empty, Qt::LeftButton, Qt::LeftButton);
        test::send(space, QEvent::MouseButtonRelease, empty, Qt::LeftButton, Qt::NoButton);
        QCOMPARE(int(w->document().curve(id)->spec.points.size()), points);
        QVERIFY(w->statusBar()->currentMessage().contains(QStringLiteral("Top, Front and Right")));
        QCOMPARE(w->selection().points(), std::vector<int>{1});
        action(*w, "actionSelectTool")->trigger();
        // a Shift-click in the Right pane adds to it
        view::CurveView* right = pane(*w, "rightCanvas");
        const QPoint q = inPane(right, w->document().curve(id)->spec.points[3]);
        test::send(right->viewport(), QEvent::MouseButtonPress, q, Qt::LeftButton, Qt::LeftButton, Qt::ShiftModifier);
        test::send(right->viewport(), QEvent::MouseButtonRelease, q, Qt::LeftButton, Qt::NoButton, Qt::ShiftModifier);
        QCOMPARE(w->selection().points(), (std::vector<int>{1, 3}));
        QCOMPARE(w->viewArea()->activeCanvas(), right);
        QCOMPARE(w->shownView(), engine::StandardView::Right);
        const double rightZoom = right->zoom(), topZoom = w->canvas()->zoom();
        action(*w, "actionZoomIn")->trigger();
        QVERIFY(right->zoom() > rightZoom * 1.1);
        QCOMPARE(w->canvas()->zoom(), topZoom);
        // a click on the 3-D view's buttons makes it the active pane too
        QTest::mouseClick(space->findChild<QToolButton*>(QStringLiteral("spaceViewTop")), Qt::LeftButton);
        QCOMPARE(w->viewArea()->activeSpaceView(), space);
        QCOMPARE(space->camera().elevation, std::numbers::pi / 2);
        test::closeWindow(w);
    }

    void anOrbitChangesNothingInTheDocument()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        addSpaceCurve(*w);
        QTest::keySequence(w.get(), action(*w, "actionView3D")->shortcut());
        QCOMPARE(w->viewArea()->shown(), view::ViewArea::Shown::Space);
        view::SpaceView* space = w->viewArea()->spaceView();
        QVERIFY(space && space->isVisible() && !w->canvas()->isVisible());
        const model::Project before = w->document().project();
        const int steps = w->document().undoStack().count();
        const double azimuth = space->camera().azimuth, elevation = space->camera().elevation;
        const QPoint corner(space->width() - 30, space->height() - 30);  // empty space
        test::drag(space, corner, corner + QPoint(-80, -40));
        QVERIFY(space->camera().azimuth != azimuth && space->camera().elevation != elevation);
        // middle button orbits too; Shift pans; the wheel zooms
        const auto target = space->camera().target;
        test::drag(space, corner, corner + QPoint(-20, 0), 5, true, Qt::MiddleButton);
        test::send(space, QEvent::MouseButtonPress, corner, Qt::LeftButton, Qt::LeftButton, Qt::ShiftModifier);
        test::send(space, QEvent::MouseMove, corner + QPoint(-30, -30), Qt::NoButton, Qt::LeftButton, Qt::ShiftModifier);
        test::send(space, QEvent::MouseButtonRelease, corner + QPoint(-30, -30), Qt::LeftButton, Qt::NoButton, Qt::ShiftModifier);
        QVERIFY(space->camera().target != target);
        const double zoom = space->camera().zoom;
        QWheelEvent wheel(QPointF(100, 100), space->mapToGlobal(QPointF(100, 100)), QPoint(), QPoint(0, 120), Qt::NoButton,
                          Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(space, &wheel);
        QVERIFY(space->camera().zoom > zoom);
        // and the standard views and perspective from the buttons
        space->findChild<QToolButton*>(QStringLiteral("spaceViewFront"))->click();
        QCOMPARE(space->camera().elevation, 0.0);
        space->findChild<QToolButton*>(QStringLiteral("spaceViewPerspective"))->click();
        QVERIFY(space->camera().perspective);
        QVERIFY(space->grab().width() > 0);  // paints in perspective
        QCOMPARE(w->document().undoStack().count(), steps);
        QVERIFY(w->document().project() == before);
        QVERIFY(w->document().undoStack().isClean() || steps > 0);
        test::closeWindow(w);
    }

    void aDragIn3DMovesThePointInThePlaneFacingTheViewer()
    {
        for (const bool perspective : {false, true}) {
            auto w = test::shownWindow();
            QVERIFY(w);
            const auto id = addSpaceCurve(*w);
            action(*w, "actionView3D")->trigger();
            view::SpaceView* space = w->viewArea()->spaceView();
            space->setPerspective(perspective);
            space->zoomToFit();
            const Vec3 before = w->document().curve(id)->spec.points[1];
            const QPoint from = at(space, before), to = from + QPoint(30, -25);
            const QPointF exactly = *space->toWidget(before) + QPointF(to - from);  // where the point should go
            test::drag(space, from, to);
            const Vec3 after = w->document().curve(id)->spec.points[1];
            const Vec3 toward = space->camera().orientation().toward();
            QVERIFY2(std::abs((after - before).dot(toward)) < 1e-9, "moved in the plane facing the viewer");
            QVERIFY((after - before).norm() > 1.0);
            const QPointF seen = *space->toWidget(after);
            QVERIFY2(std::hypot(seen.x() - exactly.x(), seen.y() - exactly.y()) < 1e-6, "under the cursor");
            QCOMPARE(w->document().undoStack().count(), 2);  // the curve's addition, and the drag as one entry
            w->document().undoStack().undo();
            QCOMPARE(w->document().curve(id)->spec.points[1], before);
            // no shortcut edits the document under a drag; Escape puts the point back
            test::drag(space, from, to, 5, false);
            QVERIFY(w->document().curve(id)->spec.points[1] != before);
            QTest::keyClick(space, Qt::Key_Z, Qt::ControlModifier);
            QTest::keyClick(space, Qt::Key_Delete);
            QCOMPARE(w->document().undoStack().count(), 2);
            QCOMPARE(w->document().undoStack().index(), 1);
            QCOMPARE(int(w->document().curve(id)->spec.points.size()), 4);
            QTest::keyClick(space, Qt::Key_Escape);
            QCOMPARE(w->document().curve(id)->spec.points[1], before);
            test::send(space, QEvent::MouseButtonRelease, to, Qt::LeftButton, Qt::NoButton);
            QCOMPARE(w->document().curve(id)->spec.points[1], before);
            test::closeWindow(w);
        }
    }

    void aGraphDraggedIn3DStaysInThePlane()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::Function, {{0, 0, 0}, {20, 15, 0}, {40, 5, 0}, {60, 20, 0}});
        w->selection().setCurrentCurve(id);
        action(*w, "actionView3D")->trigger();
        view::SpaceView* space = w->viewArea()->spaceView();
        space->zoomToFit();
        const Vec3 before = w->document().curve(id)->spec.points[1];
        test::drag(space, at(space, before), at(space, before) + QPoint(0, -30));
        const Vec3 after = w->document().curve(id)->spec.points[1];
        QCOMPARE(after.z(), 0.0);
        QVERIFY(after != before);
        QCOMPARE(w->document().curve(id)->spec.dimension, 2);
        test::closeWindow(w);
    }

    // The space examples open in Four Views and each view shows them whole; a plane example
    // leaves the views as they are.
    void theSpaceExamplesOpenInFourViews()
    {
        for (const char* name : {"helix.curves", "trefoil-knot.curves", "pipe-route.curves"}) {
            auto w = test::shownWindow();
            QVERIFY(w);
            QVERIFY(test::openExample(*w, QLatin1String(name)));
            QCOMPARE(w->viewArea()->shown(), view::ViewArea::Shown::Four);
            QVERIFY(w->document().curveCount() == 1 && w->document().solved(w->document().curveAt(0).id));
            view::SpaceView* space = w->viewArea()->spaceView();
            for (const Vec3& p : w->document().curveAt(0).spec.points)
                QVERIFY2(space->rect().contains(at(space, p)), name);
            test::closeWindow(w);
        }
        auto w = test::shownWindow();
        QVERIFY(w);
        QVERIFY(test::openExample(*w, QStringLiteral("closed-natural.curves")));
        QCOMPARE(w->viewArea()->shown(), view::ViewArea::Shown::Top);
        test::closeWindow(w);
    }

    void theArrangementSurvivesClosingTheWindow()
    {
        double rows = 0, columns = 0;
        auto share = [](const QList<int>& sizes) { return double(sizes[0]) / (sizes[0] + sizes[1]); };
        double azimuth = 0;
        {
            auto w = test::shownWindow();
            QVERIFY(w);
            addSpaceCurve(*w);
            action(*w, "actionFourViews")->trigger();
            auto* splitters = w->findChild<QSplitter*>(QStringLiteral("fourViews"));
            QVERIFY(splitters);
            splitters->setSizes({300, 500});
            auto* upper = qobject_cast<QSplitter*>(splitters->widget(0));
            upper->setSizes({200, 600});
            rows = share(splitters->sizes());
            columns = share(upper->sizes());
            QVERIFY(std::abs(rows - 0.375) < 0.02 && std::abs(columns - 0.25) < 0.02);
            view::SpaceView* space = w->viewArea()->spaceView();
            test::drag(space, QPoint(space->width() - 20, space->height() - 20), QPoint(space->width() - 60, space->height() - 30));
            azimuth = space->camera().azimuth;
            w->document().undoStack().setClean();
            QVERIFY(w->close());
        }
        auto w = test::shownWindow();
        QVERIFY(w);
        QCOMPARE(w->viewArea()->shown(), view::ViewArea::Shown::Four);
        QVERIFY(action(*w, "actionFourViews")->isChecked());
        auto* splitters = w->findChild<QSplitter*>(QStringLiteral("fourViews"));
        QVERIFY(splitters && splitters->isVisible());
        QVERIFY(std::abs(share(splitters->sizes()) - rows) < 0.02);
        QVERIFY(std::abs(share(qobject_cast<QSplitter*>(splitters->widget(0))->sizes()) - columns) < 0.02);
        QVERIFY(std::abs(share(qobject_cast<QSplitter*>(splitters->widget(1))->sizes()) - columns) < 0.02);  // the cross
        QCOMPARE(w->viewArea()->spaceView()->camera().azimuth, azimuth);
        // back to one view: the side panes go (they would follow every edit unseen), and come back
        // with the divisions as they were; the next window opens with the one view
        QTest::keySequence(w.get(), action(*w, "actionViewFront")->shortcut());
        QCOMPARE(w->viewArea()->shown(), view::ViewArea::Shown::Front);
        QVERIFY(w->canvas()->isVisible() && !splitters->isVisible());
        QTest::qWait(1);  // the deferred deletion
        QVERIFY(!w->findChild<view::CurveView*>(QStringLiteral("frontCanvas")));
        QCOMPARE(int(w->viewArea()->canvases().size()), 1);
        action(*w, "actionFourViews")->trigger();
        QTest::qWait(1);
        QVERIFY(pane(*w, "frontCanvas") && pane(*w, "frontCanvas")->isVisible());
        QVERIFY(std::abs(share(splitters->sizes()) - rows) < 0.02);
        QVERIFY(std::abs(share(qobject_cast<QSplitter*>(splitters->widget(1))->sizes()) - columns) < 0.02);
        QTest::keySequence(w.get(), action(*w, "actionViewFront")->shortcut());
        QVERIFY(w->close());
        w = test::shownWindow();
        QCOMPARE(w->viewArea()->shown(), view::ViewArea::Shown::Front);
        QCOMPARE(w->scene()->projection().plane, view::Plane::Front);
        // a state that is not ours, or is damaged, changes nothing
        QVERIFY(!w->viewArea()->restoreState(QByteArray("not a layout")));
        QByteArray damaged = w->viewArea()->saveState();
        damaged.truncate(damaged.size() - 3);
        QVERIFY(!w->viewArea()->restoreState(damaged));
        QCOMPARE(w->viewArea()->shown(), view::ViewArea::Shown::Front);
        QVERIFY(w->close());
        QSettings().remove(QStringLiteral("window/views"));
    }
};

QTEST_MAIN(FourViewsTest)
#include "tst_four_views.moc"
