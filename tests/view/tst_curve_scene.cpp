// The scene owns the gestures: a drag of a point is one undo step named after it; Escape puts the
// point back and leaves the undo stack as it was, redo included; no key edits the curve during a
// drag; a locked curve refuses with a message; a rubber band selects, Delete removes, arrows
// nudge by a grid step; the comb's scale is automatic until set.

#include "support/view_support.h"

#include <QApplication>
#include <QMouseEvent>
#include <QSignalSpy>

using namespace curves;
using engine::Vec3;

class CurveSceneTest final : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<curves::test::Canvas> canvas;

    QWidget* viewport() const { return canvas->view->viewport(); }
    QPoint at(const Vec3& p) const { return canvas->view->mapFromScene(canvas->scene->projection().toScene(p)); }
    const model::CurveData& curve(int row) const { return canvas->doc.curveAt(row); }

    void mouse(QEvent::Type type, const QPoint& pos, Qt::MouseButtons buttons)
    {
        QMouseEvent e(type, QPointF(pos), QPointF(viewport()->mapToGlobal(pos)), type == QEvent::MouseMove ? Qt::NoButton : Qt::LeftButton,
                      buttons, Qt::NoModifier);
        QApplication::sendEvent(viewport(), &e);
    }
    void press(const QPoint& p) { mouse(QEvent::MouseButtonPress, p, Qt::LeftButton); }
    void move(const QPoint& p) { mouse(QEvent::MouseMove, p, Qt::LeftButton); }
    void release(const QPoint& p) { mouse(QEvent::MouseButtonRelease, p, Qt::NoButton); }

private slots:
    void init()
    {
        canvas = std::make_unique<curves::test::Canvas>();
        canvas->view->zoomAt(at(curve(0).spec.points[150]), 8.0);  // close enough to grab single points
    }
    void cleanup() { canvas.reset(); }

    void aDragIsOneUndoStepAndEscapeCancelsIt()
    {
        QUndoStack& stack = canvas->doc.undoStack();
        const Vec3 start = curve(0).spec.points[150];
        press(at(start));
        move(at(start) + QPoint(10, 0));
        move(at(start) + QPoint(20, 5));
        QVERIFY(canvas->scene->isDragging());
        QCOMPARE(stack.count(), 0);  // live, not yet on the stack
        release(at(start) + QPoint(20, 5));
        QCOMPARE(stack.count(), 1);
        QCOMPARE(stack.text(0), QStringLiteral("Move point 150"));
        stack.undo();
        QCOMPARE(curve(0).spec.points[150], start);
        press(at(start));
        move(at(start) + QPoint(30, 30));
        QTest::keyClick(viewport(), Qt::Key_Delete);  // ignored during the drag
        QTest::keyClick(viewport(), Qt::Key_Escape);
        release(at(start) + QPoint(30, 30));
        QCOMPARE(curve(0).spec.points[150], start);
        QCOMPARE(curve(0).spec.points.size(), std::size_t(300));
        QCOMPARE(stack.count(), 1);
        QVERIFY(stack.canRedo());
    }

    void aLockedCurveRefusesWithAMessage()
    {
        canvas->editor.setLocked(curve(0).id, true);
        QSignalSpy messages(canvas->scene.get(), &view::CurveScene::message);
        const Vec3 start = curve(0).spec.points[150];
        press(at(start));
        move(at(start) + QPoint(15, 15));
        QCOMPARE(messages.count(), 1);
        QVERIFY(messages.first().first().toString().contains(QStringLiteral("locked")));
        QCOMPARE(viewport()->cursor().shape(), Qt::ForbiddenCursor);
        release(at(start) + QPoint(15, 15));
        QCOMPARE(curve(0).spec.points[150], start);
        QVERIFY(viewport()->cursor().shape() != Qt::ForbiddenCursor);
    }

    void aBandSelectsDeleteRemovesArrowsNudge()
    {
        const auto& points = curve(0).spec.points;
        const QPoint a = at(points[149]) + QPoint(-4, -60), b = at(points[151]) + QPoint(4, 60);
        press(QPoint(std::min(a.x(), b.x()), a.y()));
        move(QPoint(std::max(a.x(), b.x()), b.y()));
        release(QPoint(std::max(a.x(), b.x()), b.y()));
        QCOMPARE(canvas->selection.points(), (std::vector<int>{149, 150, 151}));
        const Vec3 before = points[150];
        QTest::keyClick(viewport(), Qt::Key_Right);
        QCOMPARE(curve(0).spec.points[150], Vec3(before + Vec3(canvas->scene->gridStep(), 0, 0)));
        QTest::keyClick(viewport(), Qt::Key_Delete);
        QCOMPARE(curve(0).spec.points.size(), std::size_t(297));
        QCOMPARE(canvas->doc.undoStack().count(), 2);
    }

    void theCombScaleIsAutomaticUntilSet()
    {
        QSignalSpy scales(canvas->scene.get(), &view::CurveScene::combScaleChanged);
        canvas->scene->setShowComb(true);
        QVERIFY(!scales.isEmpty() && scales.last().at(1).toBool());
        canvas->scene->setCombScale(2.0);
        QCOMPARE(canvas->scene->combScale(), 2.0);
        QVERIFY(!scales.last().at(1).toBool());
        canvas->view->zoomAt(QPoint(100, 100), 2.0);
        QCOMPARE(canvas->scene->combScale(), 2.0);  // a set scale stays
        canvas->scene->setAutomaticCombScale();
        QVERIFY(scales.last().at(1).toBool());
    }
};

QTEST_MAIN(CurveSceneTest)
#include "tst_curve_scene.moc"
