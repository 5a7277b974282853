// The Top, Front and Right views (View menu, Ctrl+1..3): a drag moves a point, a Bézier control
// point or a Hermite tangent in the view's plane only, the third coordinate kept bit for bit; the
// Add tool puts a point at the depth of the curve's nearest point; a plane curve moved out of its
// plane becomes 3-D in the same undo step (a graph stays flat); the status bar names the axes;
// export and print draw the chosen view; 2-D on a space curve asks first.

#include "support/gui_support.h"
#include "support/printed_page.h"

#include "app/export_dialog.h"
#include "app/panels/properties_panel.h"
#include "view/curve_scene.h"

#include <QComboBox>
#include <QFile>
#include <QLabel>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

using namespace curves;
using curves::test::action;
using engine::CurveKind;
using engine::Vec3;

namespace {

struct PlaneCase {
    const char* action;
    view::Plane plane;
    int horizontal, vertical, depth;
};
constexpr PlaneCase planes[] = {
    {"actionViewTop", view::Plane::Top, 0, 1, 2},
    {"actionViewFront", view::Plane::Front, 0, 2, 1},
    {"actionViewRight", view::Plane::Right, 1, 2, 0},
};

// A 3-D curve added through the editor, as the user's Add would.
model::CurveId add3d(app::MainWindow& w, CurveKind kind, std::vector<Vec3> points, std::vector<Vec3> tangents = {})
{
    model::CurveData c;
    c.name = QStringLiteral("space");
    c.spec.kind = kind;
    c.spec.dimension = 3;
    c.spec.points = std::move(points);
    c.spec.tangents = std::move(tangents);
    return w.editor().addCurve(std::move(c));
}

}  // namespace

class ViewPlanesTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void aDragMovesPointsAndControlsInTheViewPlaneOnly()
    {
        for (const CurveKind kind : {CurveKind::CatmullRom, CurveKind::Bezier})
            for (const PlaneCase& c : planes) {
                auto w = test::shownWindow();
                QVERIFY(w);
                const std::vector<Vec3> points = kind == CurveKind::Bezier
                    ? std::vector<Vec3>{{10, 20, 30}, {40, 55, 65}, {70, 20, 10}, {90, 45, 35}}
                    : std::vector<Vec3>{{10, 20, 30}, {40, 55, 65}, {70, 20, 10}};
                const auto id = add3d(*w, kind, points);
                w->selection().setCurrentCurve(id);
                action(*w, c.action)->trigger();
                QCOMPARE(w->scene()->projection().plane, c.plane);
                const Vec3 before = w->document().curve(id)->spec.points[1];
                const QPoint from = test::toViewport(*w, before);
                test::drag(w->canvas()->viewport(), from, from + QPoint(40, -30));
                const Vec3 after = w->document().curve(id)->spec.points[1];
                QVERIFY2(after[c.horizontal] > before[c.horizontal] && after[c.vertical] > before[c.vertical],
                         qPrintable(QStringLiteral("%1: (%2, %3, %4)").arg(QLatin1String(c.action)).arg(after.x()).arg(after.y()).arg(after.z())));
                QCOMPARE(after[c.depth], before[c.depth]);  // bit for bit
                w->document().undoStack().undo();
                QCOMPARE(w->document().curve(id)->spec.points[1], before);
                test::closeWindow(w);
            }
    }

    void aTangentDragKeepsItsDepthComponent()
    {
        for (const PlaneCase& c : planes) {
            auto w = test::shownWindow();
            QVERIFY(w);
            const Vec3 m(30, 24, 18);
            const auto id = add3d(*w, CurveKind::Hermite, {{0, 0, 0}, {60, 10, 20}}, {m, m});
            w->selection().setCurrentCurve(id);
            action(*w, c.action)->trigger();
            const Vec3 p0 = w->document().curve(id)->spec.points[0];
            const QPoint knob = w->canvas()->mapFromScene(view::HandlesItem::tangentKnob(p0, m, w->scene()->projection()));
            test::drag(w->canvas()->viewport(), knob, knob + QPoint(25, 20));
            const Vec3 after = w->document().curve(id)->spec.tangents[0];
            QVERIFY2(after != m, c.action);
            QCOMPARE(after[c.depth], m[c.depth]);
            test::closeWindow(w);
        }
    }

    void theAddToolPlacesPointsAtTheNearestPointsDepth()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = add3d(*w, CurveKind::CatmullRom, {{0, 5, 0}, {50, 25, 40}, {100, 45, 80}});
        w->selection().setCurrentCurve(id);
        action(*w, "actionViewFront")->trigger();
        action(*w, "actionAddTool")->trigger();
        // click near the last point, seen from the front: the new point takes its y (45)
        const QPoint near = test::toViewport(*w, Vec3(100, 0, 80)) + QPoint(30, -10);
        test::send(w->canvas()->viewport(), QEvent::MouseButtonPress, near, Qt::LeftButton, Qt::LeftButton);
        test::send(w->canvas()->viewport(), QEvent::MouseButtonRelease, near, Qt::LeftButton, Qt::NoButton);
        const auto& pts = w->document().curve(id)->spec.points;
        QCOMPARE(pts.size(), std::size_t(4));
        QCOMPARE(pts.back().y(), 45.0);
        QVERIFY(pts.back().x() > 100 && pts.back().z() > 80);
        test::closeWindow(w);
    }

    void aPlaneCurveBecomes3DWhenAPointLeavesItsPlaneInOneStep()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::CatmullRom, {{0, 0, 0}, {50, 30, 0}, {100, 0, 0}});
        w->selection().setCurrentCurve(id);
        action(*w, "actionViewFront")->trigger();
        const int steps = w->document().undoStack().count();
        const QPoint from = test::toViewport(*w, Vec3(50, 30, 0));
        test::drag(w->canvas()->viewport(), from, from + QPoint(40, -30));
        const model::CurveData* c = w->document().curve(id);
        QVERIFY(c->spec.points[1].x() > 50 && c->spec.points[1].z() > 0);
        QCOMPARE(c->spec.points[1].y(), 30.0);
        QCOMPARE(c->spec.dimension, 3);
        QCOMPARE(w->document().undoStack().count(), steps + 1);  // the move and the change to 3-D together
        QVERIFY(w->document().undoStack().undoText().contains(QStringLiteral("becomes 3-D")));
        w->document().undoStack().undo();
        QCOMPARE(w->document().curve(id)->spec.dimension, 2);
        QCOMPARE(w->document().curve(id)->spec.points[1], Vec3(50, 30, 0));
        w->document().undoStack().redo();
        QCOMPARE(w->document().curve(id)->spec.dimension, 3);

        // the Add tool in a side view: a new plane curve's point out of the plane, one step too
        const auto flat = w->editor().addCurve(CurveKind::Natural, {{0, 0, 0}, {20, 10, 0}});
        w->selection().setCurrentCurve(flat);
        action(*w, "actionAddTool")->trigger();
        const int before = w->document().undoStack().count();
        const QPoint above = test::toViewport(*w, Vec3(30, 10, 15));
        test::send(w->canvas()->viewport(), QEvent::MouseButtonPress, above, Qt::LeftButton, Qt::LeftButton);
        test::send(w->canvas()->viewport(), QEvent::MouseButtonRelease, above, Qt::LeftButton, Qt::NoButton);
        QCOMPARE(w->document().curve(flat)->spec.dimension, 3);
        QCOMPARE(w->document().curve(flat)->spec.points.back().y(), 10.0);  // the nearest point's depth
        QCOMPARE(w->document().undoStack().count(), before + 1);
        w->document().undoStack().undo();
        QCOMPARE(w->document().curve(flat)->spec.dimension, 2);
        QCOMPARE(w->document().curve(flat)->spec.points.size(), std::size_t(2));
        test::closeWindow(w);
    }

    void aGraphStaysInThePlaneWithAWordWhy()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::Function, {{0, 0, 0}, {50, 30, 0}, {100, 0, 0}});
        w->selection().setCurrentCurve(id);
        action(*w, "actionViewFront")->trigger();
        const QPoint from = test::toViewport(*w, Vec3(50, 30, 0));
        test::drag(w->canvas()->viewport(), from, from + QPoint(40, -30));
        const Vec3 after = w->document().curve(id)->spec.points[1];
        QVERIFY(after.x() > 50);
        QCOMPARE(after.z(), 0.0);
        QCOMPARE(w->document().curve(id)->spec.dimension, 2);
        QVERIFY(w->statusBar()->currentMessage().contains(QStringLiteral("stays in the x–y plane")));
        test::closeWindow(w);
    }

    void propertiesReadOutTheSpaceCurvesCurvatureAndTorsion()
    {
        auto w = test::shownWindow();
        QVERIFY(w && test::openExample(*w, QStringLiteral("helix.curves")));
        auto* readout = w->findChild<QLabel*>(QStringLiteral("curvature"));
        QVERIFY(readout);
        // a helix of radius 20 and pitch 10 (c = 10 / 2 pi): kappa = a / (a² + c²), tau = c / (a² + c²)
        const QRegularExpression numbers(QStringLiteral("max κ ([0-9.e+-]+) /mm, max τ ([0-9.e+-]+) /mm"));
        const auto m = numbers.match(readout->text());
        QVERIFY2(m.hasMatch(), qPrintable(readout->text()));
        const double c = 10.0 / (2 * 3.14159265358979), kappa = 20 / (400 + c * c), tau = c / (400 + c * c);
        // eight points a turn: the interpolant is within a few per cent, and bends more at its free ends
        QVERIFY2(m.captured(1).toDouble() >= 0.95 * kappa && m.captured(1).toDouble() <= 1.5 * kappa, qPrintable(readout->text()));
        QVERIFY2(m.captured(2).toDouble() >= 0.9 * tau && m.captured(2).toDouble() <= 3 * tau, qPrintable(readout->text()));
        test::closeWindow(w);
    }

    void theStatusBarNamesTheAxesOfTheView()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        w->editor().addCurve(CurveKind::CatmullRom, {{0, 0, 0}, {50, 30, 0}});
        for (const PlaneCase& c : planes) {
            QTest::keySequence(w.get(), action(*w, c.action)->shortcut());
            QCOMPARE(w->scene()->projection().plane, c.plane);
            test::send(w->canvas()->viewport(), QEvent::MouseMove, QPoint(200, 200), Qt::NoButton, Qt::NoButton);
            QString shown;
            for (const QLabel* label : w->statusBar()->findChildren<QLabel*>())
                shown += label->text() + QLatin1Char('|');
            QVERIFY2(shown.contains(QRegularExpression(QStringLiteral("(^|\\|)%1 -?[0-9.]+  %2 -?[0-9.]+ mm")
                                                           .arg(QLatin1Char(char('x' + c.horizontal)))
                                                           .arg(QLatin1Char(char('x' + c.vertical))))),
                     qPrintable(shown));
        }
        test::closeWindow(w);
    }

    // 2-D in the Properties panel asks before it moves points onto z = 0: Cancel keeps the curve
    // as it is, Flatten flattens it in one undo step; a 3-D curve that is already flat is not asked.
    void makingASpaceCurve2DAsksFirst()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = add3d(*w, CurveKind::CatmullRom, {{0, 0, 0}, {20, 10, 30}, {40, 0, -5}});
        w->selection().setCurrentCurve(id);
        auto* dimension = w->propertiesPanel()->findChild<QComboBox*>(QStringLiteral("dimension"));
        QVERIFY(dimension && dimension->isEnabled() && dimension->currentIndex() == 1);
        QString asked;
        test::answerNextMessageBox(QMessageBox::Cancel, &asked);
        dimension->setCurrentIndex(0);
        emit dimension->activated(0);
        QVERIFY2(asked.contains(QStringLiteral("2 points")) && asked.contains(QStringLiteral("-5 to 30")), qPrintable(asked));
        QCOMPARE(w->document().curve(id)->spec.dimension, 3);
        QCOMPARE(dimension->currentIndex(), 1);  // the form shows what the curve is
        const int steps = w->document().undoStack().count();
        test::clickInNextModal(QStringLiteral("flattenButton"));
        emit dimension->activated(0);
        QCOMPARE(w->document().curve(id)->spec.dimension, 2);
        QCOMPARE(w->document().curve(id)->spec.points[1], Vec3(20, 10, 0));
        QCOMPARE(w->document().undoStack().count(), steps + 1);
        w->document().undoStack().undo();
        QCOMPARE(w->document().curve(id)->spec.points[1], Vec3(20, 10, 30));
        // flat already: no question
        const auto flat = add3d(*w, CurveKind::CatmullRom, {{0, 0, 0}, {20, 10, 0}});
        w->selection().setCurrentCurve(flat);
        emit dimension->activated(0);
        QCOMPARE(w->document().curve(flat)->spec.dimension, 2);
        test::closeWindow(w);
    }

    // Printing the front view of an upright 100 mm line prints a 100 mm line at true scale (the
    // top view would print a dot), and the footer names the view.
    void printingDrawsTheChosenView()
    {
        model::Project p;
        model::CurveData post;
        post.name = QStringLiteral("Post");
        post.spec.kind = CurveKind::Natural;
        post.spec.dimension = 3;
        post.spec.points = {Vec3(0, 0, 0), Vec3(0, 0, 100)};
        post.style = {Qt::black, 0.8};
        p.curves.push_back(post);
        const test::PrintedPage page = test::printed(p, QStringLiteral("post.curves"), {false, false, engine::StandardView::Front});
        QVERIFY2(!page.image.isNull(), "pdftoppm (poppler-utils) rendered nothing");
        const QRect ink = page.inkAboveFooter();  // one pixel per millimetre: the post is 100 px tall
        QVERIFY2(std::abs(ink.height() - 1 - 100) <= 2, qPrintable(QStringLiteral("%1 mm").arg(ink.height() - 1)));
        QVERIFY(page.text.contains(QStringLiteral("post.curves — Front (x–z) view — scale 1:1")));
    }

    // File > Export starts at the view the canvas shows; its View combo picks another, and DXF
    // (the true 3-D curves) has none.
    void theExportDialogDrawsTheChosenView()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        add3d(*w, CurveKind::CatmullRom, {{0, 0, 0}, {20, 10, 30}, {40, 0, 10}});
        QTest::keySequence(w.get(), action(*w, "actionViewFront")->shortcut());
        QTemporaryDir dir;
        const QString target = dir.filePath(QStringLiteral("front.svg"));
        bool checked = false;
        test::whenModal([](QWidget* d) { return qobject_cast<app::ExportDialog*>(d) != nullptr; }, [&](QWidget* d) {
            auto* dialog = static_cast<app::ExportDialog*>(d);
            auto* view = dialog->findChild<QComboBox*>(QStringLiteral("view"));
            QVERIFY(view && view->isEnabled());
            QCOMPARE(dialog->options().view, engine::StandardView::Front);
            dialog->setPath(dir.filePath(QStringLiteral("x.dxf")));
            QVERIFY(!view->isEnabled());
            QCOMPARE(dialog->options().view, engine::StandardView::Top);
            dialog->setPath(target);
            QVERIFY(view->isEnabled());
            checked = true;
            dialog->accept();
        });
        action(*w, "actionExport")->trigger();
        QVERIFY(checked);
        QFile f(target);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.readAll().contains("<desc>Front (x–z) view</desc>"));
        test::closeWindow(w);
    }
};

QTEST_MAIN(ViewPlanesTest)
#include "tst_view_planes.moc"
