// The canvas paints incrementally and exactly: after random local edits, pans (scroll bars and
// middle drags) and zooms, with the grid, control polygon and curvature comb shown, the pixels
// the view painted bit by bit equal a full repaint of the same scene (this catches smeared axis
// labels after a pan, and a picture shifted by a fraction of a pixel).

#include "support/view_support.h"

#include <QApplication>
#include <QMouseEvent>
#include <QScreen>
#include <QScrollBar>
#include <QWindow>

#include <random>

using namespace curves;
using engine::Vec3;

namespace {

// Qt's raster engine blends through a clip region (several rectangles, as partial repaints have)
// with coverage arithmetic that may round a channel differently by one from a rectangular clip:
// that much is allowed, nothing more. A smeared label or a picture shifted by a fraction of a
// pixel differs by tens to hundreds.
constexpr int blendRounding = 2;

int channelDifference(QRgb a, QRgb b)
{
    return std::max({std::abs(qRed(a) - qRed(b)), std::abs(qGreen(a) - qGreen(b)), std::abs(qBlue(a) - qBlue(b)),
                     std::abs(qAlpha(a) - qAlpha(b))});
}

}  // namespace

class CurveViewTest final : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<curves::test::Canvas> canvas;

    // What the window shows now: the backing store the view painted into, step by step.
    QImage shown() const
    {
        QApplication::processEvents();
        QApplication::processEvents();
        view::CurveView& v = *canvas->view;
        const QImage window = v.windowHandle()->screen()->grabWindow(v.winId()).toImage();
        return window.copy(QRect(v.viewport()->mapTo(&v, QPoint(0, 0)), v.viewport()->size()));
    }

    void middleDrag(const QPoint& from, const QPoint& to)
    {
        QWidget* vp = canvas->view->viewport();
        auto send = [vp](QEvent::Type type, const QPoint& at, Qt::MouseButton button, Qt::MouseButtons buttons) {
            QMouseEvent e(type, QPointF(at), QPointF(vp->mapToGlobal(at)), button, buttons, Qt::NoModifier);
            QApplication::sendEvent(vp, &e);
        };
        send(QEvent::MouseButtonPress, from, Qt::MiddleButton, Qt::MiddleButton);
        for (int k = 1; k <= 4; ++k) {
            send(QEvent::MouseMove, from + (to - from) * k / 4, Qt::NoButton, Qt::MiddleButton);
            QApplication::processEvents();  // each step paints, as a real pan does
        }
        send(QEvent::MouseButtonRelease, to, Qt::MiddleButton, Qt::NoButton);
    }

    void compareWithAFullRepaint(int step)
    {
        const QImage incremental = shown();
        canvas->view->viewport()->update();
        const QImage full = shown();
        QCOMPARE(incremental.size(), full.size());
        int differing = 0;
        QRect where;
        QImage marked = full.convertToFormat(QImage::Format_RGB32);
        for (int y = 0; y < full.height(); ++y)
            for (int x = 0; x < full.width(); ++x)
                if (channelDifference(incremental.pixel(x, y), full.pixel(x, y)) > blendRounding) {
                    ++differing;
                    where = where.united(QRect(x, y, 1, 1));
                    marked.setPixel(x, y, qRgb(255, 0, 255));
                }
        if (differing > 0) {  // for a person to look at
            incremental.save(QStringLiteral("incremental-%1.png").arg(step));
            full.save(QStringLiteral("full-%1.png").arg(step));
            marked.save(QStringLiteral("differences-%1.png").arg(step));
        }
        QVERIFY2(differing == 0, qPrintable(QStringLiteral("step %1: %2 pixels differ in (%3, %4) %5 x %6 (saved incremental-%1.png, full-%1.png)")
                                                .arg(step).arg(differing).arg(where.x()).arg(where.y()).arg(where.width()).arg(where.height())));
    }

private slots:
    void init() { canvas = std::make_unique<curves::test::Canvas>(); }
    void cleanup() { canvas.reset(); }

    void incrementalPaintingEqualsAFullRepaint()
    {
        model::Document& doc = canvas->doc;
        view::CurveView& v = *canvas->view;
        canvas->scene->setShowControlPolygon(true);
        canvas->scene->setShowComb(true);
        std::mt19937_64 rng(9);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
        for (int step = 0; step < 120; ++step) {
            switch (pick(6)) {
            case 0:
            case 1: {  // a local edit of one point, as a drag step makes it
                const model::CurveData& c = doc.curveAt(pick(doc.curveCount()));
                const int i = pick(int(c.spec.points.size()));
                canvas->editor.movePoints(c.id, {i}, {Vec3(c.spec.points[std::size_t(i)] + Vec3(3 * u(rng), 3 * u(rng), 0))});
                break;
            }
            case 2:  // a pan by the scroll bars
                v.horizontalScrollBar()->setValue(v.horizontalScrollBar()->value() + pick(41) - 20);
                v.verticalScrollBar()->setValue(v.verticalScrollBar()->value() + pick(41) - 20);
                break;
            case 3: {  // a middle-button pan
                const QPoint from(100 + pick(300), 100 + pick(200));
                middleDrag(from, from + QPoint(pick(61) - 30, pick(61) - 30));
                break;
            }
            case 4:
                v.zoomAt(QPoint(pick(640), pick(420)), step % 2 ? 1.3 : 1 / 1.25);
                break;
            default:
                canvas->selection.selectPoints({pick(20)});
                break;
            }
            QApplication::processEvents();
            if (step % 8 == 7)
                compareWithAFullRepaint(step);
        }
    }

    void zoomKeepsThePointUnderTheCursorAndFitShowsEverything()
    {
        view::CurveView& v = *canvas->view;
        const QPoint cursor(200, 150);
        for (double factor : {2.5, 1.2, 0.3, 7.0, 1.0 / 1.2}) {
            const QPointF scenePoint = v.mapToScene(cursor);
            v.zoomAt(cursor, factor);
            // the view scrolls by whole pixels: the point stays within a pixel each way
            const QPoint d = v.mapFromScene(scenePoint) - cursor;
            QVERIFY2(std::abs(d.x()) <= 1 && std::abs(d.y()) <= 1,
                     qPrintable(QStringLiteral("%1, %2").arg(v.mapFromScene(scenePoint).x()).arg(v.mapFromScene(scenePoint).y())));
        }
        v.zoomToFit();
        QVERIFY(v.mapToScene(v.viewport()->rect()).boundingRect().contains(canvas->scene->contentRect()));
    }
};

QTEST_MAIN(CurveViewTest)
#include "tst_curve_view.moc"
