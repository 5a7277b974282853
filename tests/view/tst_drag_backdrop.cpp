// While a curve is dragged the view paints the others from tiles: the picture is the one the view
// paints without them (the curves above the dragged one still cover it), a change to another
// curve or a zoom during the drag shows at once, and the tiles are gone when the drag ends. No
// tiles are used while the ghosts of other kinds lie under the curves.

#include "model/point_drag.h"
#include "support/view_support.h"
#include "view/drag_backdrop.h"

#include <QImage>
#include <QScreen>

#include <random>

using namespace curves;
using engine::CurveKind;
using engine::Vec3;

namespace {

// The largest difference of any colour channel between two pictures of the same size.
int largestDifference(const QImage& a, const QImage& b)
{
    int largest = 0;
    for (int y = 0; y < a.height(); ++y)
        for (int x = 0; x < a.width(); ++x) {
            const QRgb p = a.pixel(x, y), q = b.pixel(x, y);
            largest = std::max({largest, std::abs(qRed(p) - qRed(q)), std::abs(qGreen(p) - qGreen(q)), std::abs(qBlue(p) - qBlue(q))});
        }
    return largest;
}

}  // namespace

class DragBackdropTest final : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<test::Canvas> canvas;

    [[nodiscard]] view::DragBackdrop& backdrop() const { return *view::DragBackdrop::of(canvas->view->viewport()); }
    [[nodiscard]] QImage picture() const { return canvas->view->viewport()->grab().toImage().convertToFormat(QImage::Format_RGB32); }
    void setColour(int row, const QColor& colour)
    {
        model::CurveStyle style = canvas->doc.curveAt(row).style;
        style.color = colour;
        style.width = 1.5;
        canvas->editor.setStyle(canvas->doc.curveAt(row).id, style);
    }

private slots:
    void init()
    {
        canvas = std::make_unique<test::Canvas>();
        // the long wave (row 0) crosses the closed cardinal spline (row 2), which lies above it
        setColour(0, QColor(220, 30, 30));
        setColour(2, QColor(20, 160, 40));
        QApplication::processEvents();
    }
    void cleanup() { canvas.reset(); }

    void theDraggedFramesAreThePictureWithoutTiles()
    {
        const model::CurveId id = canvas->doc.curveAt(0).id;
        auto drag = canvas->editor.beginPointDrag(id, {20});
        QVERIFY(backdrop().lifted());
        for (int step = 1; step <= 5; ++step) {  // frames repainted where the drag changed them
            drag->moveTo({Vec3(20, 2.0 * step, 0)});
            QApplication::processEvents();
        }
        const QImage lifted = picture();
        QVERIFY(backdrop().tilesPainted() > 0);
        QVERIFY(backdrop().inUse());
        QVERIFY(drag->commit());
        QVERIFY(!backdrop().lifted());
        const QImage plain = picture();
        QVERIFY(!backdrop().inUse());
        // compositing the tile of the curves above may round a channel by a step or two
        const int difference = largestDifference(lifted, plain);
        QVERIFY2(difference <= 2, qPrintable(QString::number(difference)));
    }

    void anotherCurveChangedOrAZoomDuringTheDragShowsAtOnce()
    {
        const model::CurveId id = canvas->doc.curveAt(0).id;
        auto drag = canvas->editor.beginPointDrag(id, {20});
        drag->moveTo({Vec3(20, 3, 0)});
        (void)picture();  // every tile painted
        auto withoutTiles = [this] {
            view::DragBackdrop& b = backdrop();
            QGraphicsItem* lifted = const_cast<QGraphicsItem*>(b.lifted());
            b.lift(nullptr);
            const QImage plain = picture();
            b.lift(lifted);
            return plain;
        };
        setColour(2, QColor(40, 40, 220));  // the curve above, under tiles already painted
        QImage lifted = picture();
        QVERIFY(backdrop().inUse());
        int difference = largestDifference(lifted, withoutTiles());
        QVERIFY2(difference <= 2, qPrintable(QString::number(difference)));
        canvas->view->zoomAt(QPoint(200, 200), 1.5);
        drag->moveTo({Vec3(20, 4, 0)});
        lifted = picture();
        difference = largestDifference(lifted, withoutTiles());
        QVERIFY2(difference <= 2, qPrintable(QString::number(difference)));
    }

    void theGhostsOfOtherKindsKeepTheUsualPainting()
    {
        canvas->scene->setCompareKinds(true);
        auto drag = canvas->editor.beginPointDrag(canvas->doc.curveAt(0).id, {20});
        QVERIFY(!backdrop().lifted());
        drag->cancel();
        canvas->scene->setCompareKinds(false);
        auto second = canvas->editor.beginPointDrag(canvas->doc.curveAt(0).id, {20});
        QVERIFY(backdrop().lifted());
    }

    // Frames painted step by step, each where the drag changed it, leave on the screen (the
    // window's backing store, not a fresh paint) exactly what was there once the drag is undone:
    // no pixel of a tile differs from the view's own paint, not even along a tile's edge.
    void aCancelledDragLeavesTheScreenAsItWas()
    {
        model::Project p;
        std::mt19937 random(3);
        std::uniform_real_distribution<double> offset(0.0, 7.0);
        const QColor colours[] = {QColor(214, 39, 40), QColor(44, 160, 44), QColor(31, 119, 180), QColor(148, 103, 189), QColor(255, 127, 14)};
        for (int r = 0; r < 30; ++r)  // 900 small curves, overlapping their neighbours
            for (int c = 0; c < 30; ++c) {
                std::vector<Vec3> points;
                for (int k = 0; k < 5; ++k)
                    points.push_back(Vec3(4.0 * c + offset(random), 4.0 * r + offset(random), 0));
                p.curves.push_back(test::makeCurve(CurveKind::CatmullRom, points));
                p.curves.back().style.color = colours[(r + c) % 5];
                p.curves.back().style.width = 0.6;
            }
        canvas->doc.reset(p);
        canvas->view->zoomToFit();
        const model::CurveId id = canvas->doc.curveAt(465).id;
        canvas->selection.setCurrentCurve(id);
        QApplication::processEvents();
        auto onScreen = [this] {
            QWidget* window = canvas->view->window();
            const QWidget* viewport = canvas->view->viewport();
            const QPoint at = viewport->mapTo(window, QPoint(0, 0));
            return window->screen()->grabWindow(window->winId(), at.x(), at.y(), viewport->width(), viewport->height()).toImage().convertToFormat(QImage::Format_RGB32);
        };
        const QImage before = onScreen();
        QVERIFY(largestDifference(before, picture()) <= 2);
        auto drag = canvas->editor.beginPointDrag(id, {2});
        QVERIFY(backdrop().lifted());
        const Vec3 start = drag->starts().front();
        for (int step = 1; step <= 60; ++step) {  // across many tiles
            drag->moveTo({start + Vec3(1.3 * step, 0.9 * step, 0)});
            QApplication::processEvents();
        }
        QVERIFY(backdrop().tilesPainted() > 10);
        drag->cancel();
        QApplication::processEvents();
        const int difference = largestDifference(onScreen(), before);
        QVERIFY2(difference <= 2, qPrintable(QString::number(difference)));
        // a drag committed, then one from where it ended, cancelled: the screen is the fresh paint
        auto first = canvas->editor.beginPointDrag(id, {2});
        for (int step = 1; step <= 20; ++step) {
            first->moveTo({start + Vec3(1.3 * step, 0.9 * step, 0)});
            QApplication::processEvents();
        }
        QVERIFY(first->commit());
        QApplication::processEvents();
        const Vec3 moved = canvas->doc.curve(id)->spec.points[2];
        auto second = canvas->editor.beginPointDrag(id, {2});
        for (int step = 1; step <= 40; ++step) {
            second->moveTo({moved + Vec3(-2.0 * step, -1.3 * step, 0)});
            QApplication::processEvents();
        }
        second->cancel();
        QApplication::processEvents();
        const int afterTwo = largestDifference(onScreen(), picture());
        QVERIFY2(afterTwo <= 2, qPrintable(QString::number(afterTwo)));
    }

    void aCurveRemovedDuringTheDragEndsTheLift()
    {
        auto drag = canvas->editor.beginPointDrag(canvas->doc.curveAt(1).id, {1});
        QVERIFY(backdrop().lifted());
        canvas->editor.removeCurves({canvas->doc.curveAt(2).id});
        QVERIFY(!backdrop().lifted());
        (void)picture();  // paints as usual, nothing dangling
    }
};

QTEST_MAIN(DragBackdropTest)
#include "tst_drag_backdrop.moc"
