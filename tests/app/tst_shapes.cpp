// The shape commands through the window (issue 12): Transform's dialog from its shortcut (rotate,
// move points, scale that asks before reshaping a chordal spline), Flip, Duplicate, Split at a
// selected point and from the curve's context menu, Join of two curves Ctrl+clicked on the
// canvas; each one undo step.

#include "support/gui_support.h"

#include "app/panels/curves_panel.h"
#include "app/transform_dialog.h"
#include "view/curve_scene.h"
#include "view/curve_view.h"
#include "view/handles_item.h"
#include "view/snap_mark_item.h"
#include "view/transform_frame_item.h"
#include "engine/analysis.h"
#include "engine/bezier_nodes.h"

#include <QCheckBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QLineEdit>
#include <QListView>
#include <QMenu>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTabWidget>
#include <QTest>

#include <numbers>

using namespace curves;
using engine::CurveKind;
using engine::Vec3;

namespace {

// Fills the next Transform dialog with `fill`, then presses Apply.
void inNextTransformDialog(std::function<void(app::TransformDialog&)> fill)
{
    test::whenModal([](QWidget* w) { return qobject_cast<app::TransformDialog*>(w) != nullptr; },
                    [fill = std::move(fill)](QWidget* w) {
                        auto* dialog = static_cast<app::TransformDialog*>(w);
                        fill(*dialog);
                        dialog->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
                    });
}

void setField(QWidget& dialog, const char* name, double value)
{
    dialog.findChild<QDoubleSpinBox*>(QLatin1String(name))->setValue(value);
}

void press(app::MainWindow& w, const char* action)
{
    QTest::keySequence(&w, test::action(w, action)->shortcut());
}

// Opens the canvas's context menu at `at`, triggers the action named `text` if it is there, and
// returns the names of every action the menu showed, separated by '|'.
QString chooseFromContextMenu(app::MainWindow& w, const QPoint& at, const QString& text)
{
    QString seen;
    QTimer::singleShot(50, [&seen, text] {
        auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
        if (!menu)
            return;
        for (QAction* a : menu->actions()) {
            seen += a->text() + QLatin1Char('|');
            if (a->text() == text)
                a->trigger();
        }
        menu->close();
    });
    QContextMenuEvent event(QContextMenuEvent::Mouse, at, w.canvas()->viewport()->mapToGlobal(at));
    QApplication::sendEvent(w.canvas()->viewport(), &event);
    return seen;
}

// The centre of a curve's tight bounding box.
Vec3 centreOf(app::MainWindow& w, model::CurveId id)
{
    const engine::Box box = engine::boundingBox(*w.document().solved(id));
    return 0.5 * (box.min + box.max);
}

double farthestFrom(const engine::PiecewiseCurve& a, const engine::AffineMap& map, const engine::PiecewiseCurve& b)
{
    double worst = 0.0;
    for (int s = 0; s < a.segmentCount(); ++s)
        for (double t : {0.0, 0.3, 0.7}) {
            const Vec3 p = map(a.point(s, t));
            worst = std::max(worst, engine::nearestPoint(b, p)->distance);
        }
    return worst;
}

}  // namespace

class ShapesTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void rotateTheCurrentCurve()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::Natural, {{0, 0, 0}, {10, 8, 0}, {20, -3, 0}, {30, 5, 0}});
        w->selection().setCurrentCurve(id);
        const engine::CurveSpec before = w->document().curve(id)->spec;
        const Vec3 centre = centreOf(*w, id);
        const int steps = w->document().undoStack().count();
        inNextTransformDialog([](app::TransformDialog& d) {
            QCOMPARE(d.mode(), app::TransformDialog::Mode::Rotate);
            setField(d, "rotateAngle", 90.0);
        });
        press(*w, "actionRotate");
        const engine::AffineMap turn = engine::rotation(std::numbers::pi / 2, centre);
        const engine::CurveSpec& after = w->document().curve(id)->spec;
        for (std::size_t i = 0; i < before.points.size(); ++i)
            QVERIFY((after.points[i] - turn(before.points[i])).norm() < 1e-12);
        QCOMPARE(w->document().undoStack().count(), steps + 1);
        QVERIFY(w->statusBar()->currentMessage().startsWith(QStringLiteral("Rotate by 90°")));
        w->document().undoStack().undo();
        QCOMPARE(w->document().curve(id)->spec, before);
        test::closeWindow(w);
    }

    void moveSelectedPointsOnly()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::CatmullRom, {{0, 0, 0}, {10, 8, 0}, {20, -3, 0}, {30, 5, 0}});
        w->selection().setCurrentCurve(id);
        w->selection().selectPoints({1, 2});
        inNextTransformDialog([](app::TransformDialog& d) {
            setField(d, "moveX", 5.0);
            setField(d, "moveY", -2.5);
        });
        press(*w, "actionMove");
        const auto& p = w->document().curve(id)->spec.points;
        QCOMPARE(p[0], Vec3(0, 0, 0));
        QCOMPARE(p[1], Vec3(15, 5.5, 0));
        QCOMPARE(p[2], Vec3(25, -5.5, 0));
        QCOMPARE(p[3], Vec3(30, 5, 0));
        test::closeWindow(w);
    }

    // A centripetal Catmull-Rom stretched in x alone: the window says why it would reshape and
    // converts to Bézier first, so the stretched curve is exactly the old one stretched.
    void stretchingAChordalSplineAsksFirst()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::CatmullRom, {{0, 0, 0}, {10, 8, 0}, {20, -3, 0}, {30, 5, 0}});
        w->selection().setCurrentCurve(id);
        const engine::PiecewiseCurve original = *w->document().solved(id);
        const Vec3 centre = centreOf(*w, id);
        const int steps = w->document().undoStack().count();
        QString question;
        inNextTransformDialog([&question](app::TransformDialog& d) {
            d.setMode(app::TransformDialog::Mode::Scale);
            d.findChild<QCheckBox*>(QStringLiteral("scaleUniform"))->setChecked(false);
            setField(d, "scaleX", 2.0);
            setField(d, "scaleY", 1.0);
            test::whenModal([](QWidget* m) { return m->objectName() == QStringLiteral("transformQuestion"); },
                            [&question](QWidget* m) {
                                question = static_cast<QMessageBox*>(m)->text();
                                m->findChild<QPushButton*>(QStringLiteral("convertButton"))->click();
                            });
        });
        press(*w, "actionScale");
        QVERIFY2(question.contains(QStringLiteral("centripetal knots")), qPrintable(question));
        const model::CurveData* c = w->document().curve(id);
        QCOMPARE(c->spec.kind, CurveKind::Bezier);
        const engine::AffineMap stretch = engine::scaling(Vec3(2, 1, 1), centre);
        QVERIFY(farthestFrom(original, stretch, *w->document().solved(id)) < 1e-9);
        QCOMPARE(w->document().undoStack().count(), steps + 1);  // conversion and scale: one step
        w->document().undoStack().undo();
        QCOMPARE(w->document().curve(id)->spec.kind, CurveKind::CatmullRom);
        test::closeWindow(w);
    }

    void flipAndDuplicate()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::Bezier, {{0, 0, 0}, {3, 4, 0}, {9, 4, 0}, {12, 0, 0}});
        w->selection().setCurrentCurve(id);
        press(*w, "actionFlipHorizontal");
        // mirrored left to right about x = 6: the first anchor is now at x = 12
        QCOMPARE(w->document().curve(id)->spec.points[0], Vec3(12, 0, 0));
        QCOMPARE(w->document().curve(id)->spec.points[1], Vec3(9, 4, 0));
        press(*w, "actionFlipVertical");
        // and top to bottom about the middle of its height, y = 1.5 (the curve rises to 3)
        QVERIFY(std::abs(w->document().curve(id)->spec.points[0].y() - 3.0) < 1e-12);
        QVERIFY(std::abs(w->document().curve(id)->spec.points[1].y() + 1.0) < 1e-12);
        const int count = w->document().curveCount();
        press(*w, "actionDuplicate");
        QCOMPARE(w->document().curveCount(), count + 1);
        const model::CurveData& copy = w->document().curveAt(w->document().rowOf(id) + 1);
        QCOMPARE(copy.name, w->document().curve(id)->name + QStringLiteral(" copy"));
        const double step = w->scene()->gridStep();
        QCOMPARE(copy.spec.points[0], w->document().curve(id)->spec.points[0] + Vec3(step, -step, 0));
        QCOMPARE(w->selection().currentCurve(), copy.id);
        test::closeWindow(w);
    }

    void splitAtTheSelectedPoint()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(
            CurveKind::Bezier, {{0, 0, 0}, {3, 4, 0}, {9, 4, 0}, {12, 0, 0}, {15, -4, 0}, {21, -4, 0}, {24, 0, 0}});
        w->selection().setCurrentCurve(id);
        const QString name = w->document().curve(id)->name;
        QVERIFY(!test::action(*w, "actionSplit")->isEnabled());
        w->selection().selectPoints({3});
        QVERIFY(test::action(*w, "actionSplit")->isEnabled());
        const int steps = w->document().undoStack().count();
        press(*w, "actionSplit");
        QCOMPARE(w->document().curveCount(), 2);
        QCOMPARE(w->document().curve(id)->spec.points.size(), std::size_t(4));
        const model::CurveData& second = w->document().curveAt(1);
        QCOMPARE(second.name, name + QStringLiteral(" part 2"));
        QCOMPARE(second.spec.points.front(), Vec3(12, 0, 0));
        QVERIFY2(w->statusBar()->currentMessage().contains(QStringLiteral("kept exactly")), qPrintable(w->statusBar()->currentMessage()));
        QCOMPARE(w->selection().curves().size(), std::size_t(2));
        QCOMPARE(w->document().undoStack().count(), steps + 1);
        w->document().undoStack().undo();
        QCOMPARE(w->document().curveCount(), 1);
        QCOMPARE(w->document().curve(id)->spec.points.size(), std::size_t(7));
        test::closeWindow(w);
    }

    // A Hobby spline: right-click a point, Fix the Direction Here keeps the curve's direction
    // there and gives it a handle; dragging the handle turns the curve; Free lets it go again.
    void aHobbyDirectionFromTheContextMenuAndItsHandle()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::Hobby, {{0, 0, 0}, {20, 15, 0}, {40, 0, 0}, {60, 10, 0}});
        w->selection().setCurrentCurve(id);
        press(*w, "actionZoomToFit");
        const auto chooseFromMenu = [&](const QString& text) {
            return chooseFromContextMenu(*w, test::toViewport(*w, w->document().curve(id)->spec.points[1]), text);
        };
        const Vec3 before = w->document().solved(id)->derivative(1, 0.0);
        QVERIFY(chooseFromMenu(QStringLiteral("Fix the Direction Here")).contains(QStringLiteral("Fix the Direction Here")));
        const auto& spec = w->document().curve(id)->spec;
        QCOMPARE(spec.tangents.size(), std::size_t(4));
        QVERIFY((spec.tangents[1] - before).norm() <= 1e-12 * before.norm());
        QVERIFY(spec.tangents[0].isZero() && spec.tangents[2].isZero());
        QVERIFY((w->document().solved(id)->derivative(1, 0.0) - before).norm() <= 1e-9 * before.norm());  // the same curve
        // its handle, at p + m/3, turns the direction
        const QPoint knob = w->canvas()->mapFromScene(view::HandlesItem::tangentKnob(spec.points[1], spec.tangents[1], w->scene()->projection()));
        test::drag(w->canvas()->viewport(), knob, knob + QPoint(0, 30));
        const Vec3 turned = w->document().curve(id)->spec.tangents[1];
        QVERIFY(turned.y() < spec.points[1].y() + before.y() && std::abs(turned.normalized().dot(before.normalized())) < 0.99);
        const Vec3 leaving = w->document().solved(id)->derivative(1, 0.0);
        const Vec3 a = leaving.normalized(), b = turned.normalized();
        QVERIFY(std::abs(a.x() * b.y() - a.y() * b.x()) <= 1e-12 && a.dot(b) > 0);  // along it
        QVERIFY(chooseFromMenu(QStringLiteral("Free the Direction Here")).contains(QStringLiteral("Free the Direction Here")));
        QVERIFY(w->document().curve(id)->spec.tangents.empty());
        w->document().undoStack().undo();
        QCOMPARE(w->document().curve(id)->spec.tangents[1], turned);
        test::closeWindow(w);
    }

    // Right-click on the curve, Split Here: cut at that place.
    void splitHereFromTheContextMenu()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::Bezier, {{0, 0, 0}, {10, 20, 0}, {30, 20, 0}, {40, 0, 0}});
        w->selection().setCurrentCurve(id);
        press(*w, "actionZoomToFit");
        const Vec3 onCurve = w->document().solved(id)->point(0, 0.5);
        const QPoint at = test::toViewport(*w, onCurve);
        const QString seen = chooseFromContextMenu(*w, at, QStringLiteral("Split Here"));
        QVERIFY2(seen.contains(QStringLiteral("Split Here")), qPrintable(seen));
        QCOMPARE(w->document().curveCount(), 2);
        const Vec3 cut = w->document().curveAt(1).spec.points.front();
        QVERIFY2((cut - onCurve).norm() < 0.5, qPrintable(QStringLiteral("cut at %1, %2").arg(cut.x()).arg(cut.y())));
        test::closeWindow(w);
    }

    // Ctrl+click a second curve on the canvas, then Join: one curve through both.
    void joinTwoCurvesPickedOnTheCanvas()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto a = w->editor().addCurve(CurveKind::Bezier, {{0, 0, 0}, {10, 20, 0}, {30, 20, 0}, {40, 0, 0}});
        const auto b = w->editor().addCurve(CurveKind::Bezier, {{80, 0, 0}, {70, -20, 0}, {50, -20, 0}, {40, 0, 0}});
        w->selection().setCurrentCurve(a);
        press(*w, "actionZoomToFit");
        QVERIFY(!test::action(*w, "actionJoin")->isEnabled());
        const QPoint onB = test::toViewport(*w, w->document().solved(b)->point(0, 0.5));
        QTest::mouseClick(w->canvas()->viewport(), Qt::LeftButton, Qt::ControlModifier, onB);
        QCOMPARE(w->selection().curves().size(), std::size_t(2));
        // the Curves panel shows both rows selected
        auto* list = w->findChild<QListView*>(QStringLiteral("curveList"));
        QCOMPARE(list->selectionModel()->selectedRows().size(), 2);
        QVERIFY(test::action(*w, "actionJoin")->isEnabled());
        press(*w, "actionJoin");
        QCOMPARE(w->document().curveCount(), 1);
        // b was reversed so that its end at (40, 0) meets a's end there
        const auto& p = w->document().curve(a)->spec.points;
        QCOMPARE(p.size(), std::size_t(7));
        QCOMPARE(p[3], Vec3(40, 0, 0));
        QCOMPARE(p[6], Vec3(80, 0, 0));
        w->document().undoStack().undo();
        QCOMPARE(w->document().curveCount(), 2);
        test::closeWindow(w);
    }

    // Several rows of the Curves panel: Delete takes them all.
    void severalCurvesInThePanel()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        for (int i = 0; i < 3; ++i)
            w->editor().addCurve(CurveKind::Natural, {{0, double(i), 0}, {10, double(i) + 1, 0}});
        auto* list = w->findChild<QListView*>(QStringLiteral("curveList"));
        QTest::mouseClick(list->viewport(), Qt::LeftButton, {}, list->visualRect(list->model()->index(0, 0)).center());
        QTest::mouseClick(list->viewport(), Qt::LeftButton, Qt::ControlModifier, list->visualRect(list->model()->index(2, 0)).center());
        QCOMPARE(w->selection().curves().size(), std::size_t(2));
        QCOMPARE(w->selection().currentCurve(), w->document().curveAt(2).id);
        const model::CurveId middle = w->document().curveAt(1).id;
        press(*w, "actionDeleteCurve");
        QCOMPARE(w->document().curveCount(), 1);
        QCOMPARE(w->document().curveAt(0).id, middle);
        test::closeWindow(w);
    }

    // Typing coordinates with the Add tool: a field opens at the first digit, Enter places the
    // point (absolute, @relative, polar), bad input keeps the field and says why, Esc closes it.
    void typedCoordinatesPlacePoints()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        press(*w, "actionAddTool");
        w->canvas()->setFocus();
        const auto type = [&w](const QString& text) {
            QTest::keyClick(w->canvas(), text.front().toLatin1());
            QLineEdit* field = w->canvas()->coordinateField();
            QVERIFY(field && field->isVisible() && field->hasFocus());
            QTest::keyClicks(field, text.mid(1));
            QTest::keyClick(field, Qt::Key_Return);
        };
        type(QStringLiteral("10, 20"));
        QCOMPARE(w->document().curveCount(), 1);
        const model::CurveId id = w->document().curveAt(0).id;
        QCOMPARE(w->document().curve(id)->spec.points.back(), Vec3(10, 20, 0));
        QVERIFY(!w->canvas()->coordinateField()->isVisible());
        type(QStringLiteral("@5, 0"));
        QCOMPARE(w->document().curve(id)->spec.points.back(), Vec3(15, 20, 0));
        type(QStringLiteral("@10<90"));
        QVERIFY((w->document().curve(id)->spec.points.back() - Vec3(15, 30, 0)).norm() < 1e-12);
        // a typo: nothing placed, the field stays, the status bar says what is expected
        type(QStringLiteral("1, 2, x"));
        QCOMPARE(w->document().curve(id)->spec.points.size(), std::size_t(3));
        QVERIFY(w->canvas()->coordinateField()->isVisible());
        QVERIFY2(w->statusBar()->currentMessage().contains(QStringLiteral("\"x\" is not a number")), qPrintable(w->statusBar()->currentMessage()));
        QTest::keyClick(w->canvas()->coordinateField(), Qt::Key_Escape);
        QVERIFY(!w->canvas()->coordinateField()->isVisible());
        QCOMPARE(w->document().undoStack().count(), 3);  // one step a point
        test::closeWindow(w);
    }

    // Bézier node types from their shortcuts (Shift+C, Shift+S, Shift+Y) and the point's context
    // menu; a drag of a smooth node's handle turns the other, of a symmetric one mirrors it, and a
    // dragged anchor carries both; each one undo step.
    void bezierNodeTypes()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::Bezier, {{0, 0, 0}, {15, 20, 0}, {40, 0, 0}, {50, 0, 0},
                                                                 {50, 15, 0}, {85, -25, 0}, {100, 0, 0}});
        w->selection().setCurrentCurve(id);
        press(*w, "actionZoomToFit");
        const auto at = [&](int i) { return w->document().curve(id)->spec.points[std::size_t(i)]; };
        QWidget* viewport = w->canvas()->viewport();
        QAction* smooth = test::action(*w, "actionNodeSmooth");
        QVERIFY(!smooth->isEnabled());  // no node selected yet
        const QPoint anchor = test::toViewport(*w, at(3));
        test::send(viewport, QEvent::MouseButtonPress, anchor, Qt::LeftButton, Qt::LeftButton);
        test::send(viewport, QEvent::MouseButtonRelease, anchor, Qt::LeftButton, Qt::NoButton);
        QCOMPARE(w->selection().points(), std::vector<int>{3});
        QVERIFY(smooth->isEnabled());
        QVERIFY(test::action(*w, "actionNodeCorner")->isChecked());
        const int steps = w->document().undoStack().count();
        press(*w, "actionNodeSmooth");
        QCOMPARE(w->document().undoStack().count(), steps + 1);
        QCOMPARE(engine::nodeTypeAt(w->document().curve(id)->spec, 3), engine::NodeType::Smooth);
        QVERIFY(smooth->isChecked());
        const auto collinear = [&] {
            const Vec3 in = at(2) - at(3), out = at(4) - at(3);
            return std::abs(in.x() * out.y() - in.y() * out.x()) < 1e-9 * in.norm() * out.norm() && in.dot(out) < 0;
        };
        QVERIFY(collinear());
        // the handle out of the node, dragged by the mouse: the one in turns and keeps its length
        const double inLength = (at(2) - at(3)).norm();
        test::drag(viewport, test::toViewport(*w, at(4)), test::toViewport(*w, {62, 12, 0}), 8);
        QCOMPARE(w->document().undoStack().count(), steps + 2);
        QVERIFY((at(4) - Vec3(62, 12, 0)).norm() < 2.0);
        QVERIFY(collinear());
        QVERIFY(std::abs((at(2) - at(3)).norm() - inLength) < 1e-9);
        // symmetric: the handles even out, and a drag mirrors
        press(*w, "actionNodeSymmetric");
        QVERIFY(std::abs((at(2) - at(3)).norm() - (at(4) - at(3)).norm()) < 1e-9);
        test::drag(viewport, test::toViewport(*w, at(2)), test::toViewport(*w, {40, -10, 0}), 8);
        QVERIFY(((at(2) - at(3)) + (at(4) - at(3))).norm() < 1e-9);
        // the anchor carries both handles
        const Vec3 in = at(2) - at(3), out = at(4) - at(3);
        test::drag(viewport, test::toViewport(*w, at(3)), test::toViewport(*w, {55, 10, 0}), 8);
        QVERIFY((at(3) - Vec3(55, 10, 0)).norm() < 2.0);
        QVERIFY((at(2) - at(3) - in).norm() < 1e-9 && (at(4) - at(3) - out).norm() < 1e-9);
        // Corner from the point's context menu; then a handle drag leaves the other alone
        QString seen;
        QTimer::singleShot(50, [&seen] {
            auto* menu = qobject_cast<QMenu*>(QApplication::activePopupWidget());
            if (!menu)
                return;
            for (QAction* a : menu->actions()) {
                seen += a->text() + QLatin1Char('|');
                if (a->menu() && a->menu()->objectName() == QStringLiteral("menuNodeType"))
                    for (QAction* type : a->menu()->actions())
                        if (type->objectName() == QStringLiteral("actionNodeCorner"))
                            type->trigger();
            }
            menu->close();
        });
        const QPoint node = test::toViewport(*w, at(3));
        QContextMenuEvent event(QContextMenuEvent::Mouse, node, viewport->mapToGlobal(node));
        QApplication::sendEvent(viewport, &event);
        QVERIFY2(seen.contains(QStringLiteral("Node Type")), qPrintable(seen));
        QCOMPARE(engine::nodeTypeAt(w->document().curve(id)->spec, 3), engine::NodeType::Corner);
        const Vec3 other = at(2);
        test::drag(viewport, test::toViewport(*w, at(4)), test::toViewport(*w, {60, 25, 0}), 8);
        QCOMPARE(at(2), other);
        test::closeWindow(w);
    }

    // The Transform tool (T): the knob dragged with Ctrl turns the curve by exactly 90° about the
    // frame's centre; a corner clicked, then "2" typed and Enter, scales it by 2 about the
    // opposite corner; Esc during a stretch leaves everything as it was; each one undo step.
    void transformToolOnTheCanvas()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto id = w->editor().addCurve(CurveKind::Natural, {{0, 0, 0}, {10, 8, 0}, {20, -3, 0}, {30, 5, 0}});
        w->selection().setCurrentCurve(id);
        press(*w, "actionZoomToFit");
        press(*w, "actionTransformTool");
        QCOMPARE(w->scene()->tool(), view::CurveScene::Tool::Transform);
        const auto& frameItem = w->scene()->transformFrameItem();
        QVERIFY(frameItem.frame());
        QWidget* viewport = w->canvas()->viewport();
        const auto gripAt = [&](view::Grip grip) {
            return w->canvas()->mapFromScene(view::gripPosition(*frameItem.frame(), grip, 1.0 / w->canvas()->transform().m11()));
        };
        const engine::Box box = engine::boundingBox(*w->document().solved(id));
        const Vec3 centre = 0.5 * (box.min + box.max);
        const engine::CurveSpec before = w->document().curve(id)->spec;
        const int steps = w->document().undoStack().count();
        // the knob, straight above the centre, dragged to its left: a quarter turn, Ctrl snapping it
        const QPoint knob = gripAt(view::Grip::Rotate), middle = w->canvas()->mapFromScene(frameItem.frame()->center());
        const QPoint left = middle + QPoint(-(middle.y() - knob.y()), 0);
        test::send(viewport, QEvent::MouseButtonPress, knob, Qt::LeftButton, Qt::LeftButton, Qt::ControlModifier);
        for (int k = 1; k <= 8; ++k) {
            const double a = (std::numbers::pi / 2) * k / 8;  // along the arc
            const QPoint at = middle + QPoint(int(std::lround(-std::sin(a) * (middle.y() - knob.y()))),
                                              int(std::lround(-std::cos(a) * (middle.y() - knob.y()))));
            test::send(viewport, QEvent::MouseMove, at, Qt::NoButton, Qt::LeftButton, Qt::ControlModifier);
        }
        QVERIFY(frameItem.label().startsWith(QStringLiteral("Rotate by 90°")));
        test::send(viewport, QEvent::MouseButtonRelease, left, Qt::LeftButton, Qt::NoButton, Qt::ControlModifier);
        QCOMPARE(w->document().undoStack().count(), steps + 1);
        const engine::AffineMap turn = engine::rotation(std::numbers::pi / 2, centre);
        for (std::size_t i = 0; i < before.points.size(); ++i)
            QVERIFY((w->document().curve(id)->spec.points[i] - turn(before.points[i])).norm() < 1e-9);
        w->document().undoStack().undo();
        // a corner clicked, a factor typed
        const QPoint corner = gripAt(view::Grip::TopRight);
        test::send(viewport, QEvent::MouseButtonPress, corner, Qt::LeftButton, Qt::LeftButton);
        test::send(viewport, QEvent::MouseButtonRelease, corner, Qt::LeftButton, Qt::NoButton);
        QTest::keyClicks(viewport, QStringLiteral("2"));
        QVERIFY(frameItem.label().startsWith(QStringLiteral("Scale by 2")));
        QTest::keyClick(viewport, Qt::Key_Return);
        QCOMPARE(w->document().undoStack().count(), steps + 1);
        const engine::AffineMap twice = engine::scaling({2, 2, 2}, Vec3(box.min.x(), box.min.y(), 0));
        for (std::size_t i = 0; i < before.points.size(); ++i)
            QVERIFY((w->document().curve(id)->spec.points[i] - twice(before.points[i])).norm() < 1e-9);
        w->document().undoStack().undo();
        // a stretch cancelled
        test::drag(viewport, gripAt(view::Grip::Right), gripAt(view::Grip::Right) + QPoint(60, 0), 6, false);
        QVERIFY(frameItem.label().startsWith(QStringLiteral("Scale by")));
        QTest::keyClick(viewport, Qt::Key_Escape);
        test::send(viewport, QEvent::MouseButtonRelease, gripAt(view::Grip::Right) + QPoint(60, 0), Qt::LeftButton, Qt::NoButton);
        QCOMPARE(w->document().curve(id)->spec, before);
        QCOMPARE(w->document().undoStack().index(), steps);
        test::closeWindow(w);
    }

    // Edit ▸ Preferences ▸ Grid step: a fixed step that snapping and the arrow keys use at every
    // zoom; Automatic again adapts it to the zoom.
    void aFixedGridStepFromPreferences()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto setStep = [&w](double step) {
            test::whenModal([](QWidget* d) { return d->objectName() == QStringLiteral("preferencesDialog"); },
                            [step](QWidget* d) {
                                d->findChild<QDoubleSpinBox*>(QStringLiteral("gridStep"))->setValue(step);
                                d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
                            });
            test::action(*w, "actionPreferences")->trigger();
        };
        const auto id = w->editor().addCurve(CurveKind::Natural, {{0, 0, 0}, {10, 8, 0}, {20, -3, 0}});
        w->selection().setCurrentCurve(id);
        setStep(2.5);
        QCOMPARE(w->canvas()->gridStep(), 2.5);
        QCOMPARE(w->scene()->gridStep(), 2.5);
        for (int k = 0; k < 6; ++k)  // and at any zoom
            press(*w, "actionZoomOut");
        QCOMPARE(w->scene()->gridStep(), 2.5);
        press(*w, "actionZoomToFit");
        w->selection().selectPoints({1});
        w->canvas()->setFocus();
        QTest::keyClick(w->canvas()->viewport(), Qt::Key_Right);
        QCOMPARE(w->document().curve(id)->spec.points[1], Vec3(12.5, 8, 0));
        // a drag with Snap to Grid lands on the step (the object snap suspended: Alt would stop both)
        QAction* objects = test::action(*w, "actionSnapToObjects");
        if (objects->isChecked())
            objects->trigger();
        QAction* grid = test::action(*w, "actionSnapToGrid");
        if (!grid->isChecked())
            grid->trigger();
        test::drag(w->canvas()->viewport(), test::toViewport(*w, {12.5, 8, 0}), test::toViewport(*w, {16.4, 3.1, 0}), 6);
        QCOMPARE(w->document().curve(id)->spec.points[1], Vec3(17.5, 2.5, 0));
        setStep(0.0);  // Automatic
        QCOMPARE(w->canvas()->fixedGridStep(), 0.0);
        QVERIFY(w->canvas()->gridStep() != 2.5);
        objects->trigger();
        test::closeWindow(w);
    }

    // A point dragged near another curve's end lands on it exactly, the mark saying "end" while
    // it is held; with Alt held it does not snap; Snap to Objects (Shift+O) turns it off.
    void draggedPointsSnapToObjects()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        const auto target = w->editor().addCurve(CurveKind::Bezier, {{0, 0, 0}, {10, 20, 0}, {30, 20, 0}, {40, 0, 0}});
        const auto moved = w->editor().addCurve(CurveKind::Natural, {{0, -30, 0}, {20, -25, 0}, {40, -30, 0}});
        w->selection().setCurrentCurve(moved);
        press(*w, "actionZoomToFit");
        QAction* objects = test::action(*w, "actionSnapToObjects");
        if (!objects->isChecked())
            objects->trigger();
        QWidget* viewport = w->canvas()->viewport();
        const QPoint from = test::toViewport(*w, {20, -25, 0});
        const QPoint nearEnd = test::toViewport(*w, {40, 0, 0}) + QPoint(3, 2);
        test::drag(viewport, from, nearEnd, 10, false);
        QVERIFY(w->scene()->snapMark().isVisible());
        QCOMPARE(w->scene()->snapMark().kind(), view::SnapTarget::Kind::End);
        test::send(viewport, QEvent::MouseButtonRelease, nearEnd, Qt::LeftButton, Qt::NoButton);
        QCOMPARE(w->document().curve(moved)->spec.points[1], Vec3(40, 0, 0));
        QVERIFY(!w->scene()->snapMark().isVisible());
        // with Alt the point goes where the cursor is
        w->document().undoStack().undo();
        test::send(viewport, QEvent::MouseButtonPress, from, Qt::LeftButton, Qt::LeftButton);
        for (int k = 1; k <= 10; ++k)
            test::send(viewport, QEvent::MouseMove, from + (nearEnd - from) * k / 10, Qt::NoButton, Qt::LeftButton, Qt::AltModifier);
        test::send(viewport, QEvent::MouseButtonRelease, nearEnd, Qt::LeftButton, Qt::NoButton, Qt::AltModifier);
        QVERIFY(w->document().curve(moved)->spec.points[1] != Vec3(40, 0, 0));
        QVERIFY((w->document().curve(moved)->spec.points[1] - Vec3(40, 0, 0)).norm() < 2.0);
        // off: no snap
        w->document().undoStack().undo();
        QTest::keySequence(w.get(), objects->shortcut());
        QVERIFY(!objects->isChecked());
        test::drag(viewport, from, nearEnd);
        QVERIFY(w->document().curve(moved)->spec.points[1] != Vec3(40, 0, 0));
        QTest::keySequence(w.get(), objects->shortcut());  // back on for the windows after this one
        Q_UNUSED(target);
        test::closeWindow(w);
    }
};

QTEST_MAIN(ShapesTest)
#include "tst_shapes.moc"
