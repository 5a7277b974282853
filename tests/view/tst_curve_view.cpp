// The canvas paints incrementally and exactly: after random local edits, pans (scroll bars and
// middle drags) and zooms, with the grid, control polygon and curvature comb shown, the pixels
// the view painted bit by bit equal a full repaint of the same scene (this catches smeared axis
// labels after a pan). And it observes the document exactly: a rename, a colour or a lock
// rebuilds no geometry; one tension tick rebuilds each chunk once; a drag step on a local kind
// rebuilds only the chunks it touched, with the polygon and comb shown.

#include "model/document.h"
#include "model/editor.h"
#include "model/point_drag.h"
#include "model/selection.h"
#include "support/model_support.h"
#include "view/curvature_comb.h"
#include "view/curve_path_item.h"
#include "view/curve_scene.h"
#include "view/curve_view.h"

#include <QApplication>
#include <QMouseEvent>
#include <QScreen>
#include <QScrollBar>
#include <QSignalSpy>
#include <QTest>
#include <QWindow>

#include <random>

using namespace curves;
using engine::CurveKind;
using engine::Vec3;

namespace {

std::vector<Vec3> wave(int n, double dx, double amplitude)
{
    std::vector<Vec3> points;
    for (int i = 0; i < n; ++i)
        points.push_back(Vec3(i * dx, amplitude * std::sin(i * 0.7) + (i % 3) * 0.4, 0));
    return points;
}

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
    std::unique_ptr<model::Document> doc;
    std::unique_ptr<model::Editor> editor;
    std::unique_ptr<model::Selection> selection;
    std::unique_ptr<view::CurveScene> scene;
    std::unique_ptr<view::CurveView> canvas;

    view::CurvePathItem* itemOf(model::CurveId id) const
    {
        for (QGraphicsItem* i : scene->items())
            if (auto* item = qgraphicsitem_cast<view::CurvePathItem*>(i); item && item->curveId() == id)
                return item;
        return nullptr;
    }

    // What the window shows now: the backing store the view painted into, step by step.
    QImage shown() const
    {
        QApplication::processEvents();
        QApplication::processEvents();
        const QImage window = canvas->windowHandle()->screen()->grabWindow(canvas->winId()).toImage();
        return window.copy(QRect(canvas->viewport()->mapTo(canvas.get(), QPoint(0, 0)), canvas->viewport()->size()));
    }

    void middleDrag(const QPoint& from, const QPoint& to)
    {
        QWidget* vp = canvas->viewport();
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

private slots:
    void init()
    {
        doc = std::make_unique<model::Document>();
        editor = std::make_unique<model::Editor>(*doc);
        selection = std::make_unique<model::Selection>(*doc);
        model::Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::CatmullRom, wave(300, 1.0, 6.0), QStringLiteral("Long")));
        p.curves.push_back(curves::test::makeCurve(CurveKind::Bezier, {Vec3(0, -20, 0), Vec3(40, -5, 0), Vec3(80, -40, 0), Vec3(120, -20, 0)}));
        p.curves.push_back(curves::test::makeCurve(CurveKind::Cardinal, wave(40, 3.0, 10.0)));
        p.curves.back().spec.closed = true;
        doc->reset(p);
        scene = std::make_unique<view::CurveScene>(*doc, *editor, *selection);
        canvas = std::make_unique<view::CurveView>(scene.get());
        canvas->resize(640, 420);
        canvas->show();
        QVERIFY(QTest::qWaitForWindowExposed(canvas.get()));
        selection->setCurrentCurve(doc->curveAt(0).id);
        canvas->zoomToFit();
    }

    void cleanup()
    {
        canvas.reset();
        scene.reset();
        selection.reset();
        editor.reset();
        doc.reset();
    }

    void incrementalPaintingEqualsAFullRepaint()
    {
        scene->setShowControlPolygon(true);
        scene->setShowComb(true);
        std::mt19937_64 rng(9);
        std::uniform_real_distribution<double> u(-1.0, 1.0);
        auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); };
        for (int step = 0; step < 120; ++step) {
            switch (pick(6)) {
            case 0:
            case 1: {  // a local edit of one point, as a drag step makes it
                const model::CurveData& c = doc->curveAt(pick(doc->curveCount()));
                const int i = pick(int(c.spec.points.size()));
                editor->movePoints(c.id, {i}, {Vec3(c.spec.points[std::size_t(i)] + Vec3(3 * u(rng), 3 * u(rng), 0))});
                break;
            }
            case 2:  // a pan by the scroll bars
                canvas->horizontalScrollBar()->setValue(canvas->horizontalScrollBar()->value() + pick(41) - 20);
                canvas->verticalScrollBar()->setValue(canvas->verticalScrollBar()->value() + pick(41) - 20);
                break;
            case 3: {  // a middle-button pan
                const QPoint from(100 + pick(300), 100 + pick(200));
                middleDrag(from, from + QPoint(pick(61) - 30, pick(61) - 30));
                break;
            }
            case 4:
                canvas->zoomAt(QPoint(pick(640), pick(420)), step % 2 ? 1.3 : 1 / 1.25);
                break;
            default:
                selection->selectPoints({pick(20)});
                break;
            }
            QApplication::processEvents();
            if (step % 8 != 7)
                continue;
            const QImage incremental = shown();
            canvas->viewport()->update();
            const QImage full = shown();
            QCOMPARE(incremental.size(), full.size());
            int differing = 0;
            QRect where;
            for (int y = 0; y < full.height(); ++y)
                for (int x = 0; x < full.width(); ++x)
                    if (channelDifference(incremental.pixel(x, y), full.pixel(x, y)) > blendRounding) {
                        ++differing;
                        where = where.united(QRect(x, y, 1, 1));
                    }
            if (differing > 0) {
                incremental.save(QStringLiteral("incremental-%1.png").arg(step));
                full.save(QStringLiteral("full-%1.png").arg(step));
                QImage marked = full.convertToFormat(QImage::Format_RGB32);
                for (int y = 0; y < full.height(); ++y)
                    for (int x = 0; x < full.width(); ++x)
                        if (channelDifference(incremental.pixel(x, y), full.pixel(x, y)) > blendRounding)
                            marked.setPixel(x, y, qRgb(255, 0, 255));
                marked.save(QStringLiteral("differences-%1.png").arg(step));
            }
            QVERIFY2(differing == 0, qPrintable(QStringLiteral("step %1: %2 pixels differ in (%3, %4) %5 x %6 (saved incremental-%1.png, full-%1.png)")
                                                  .arg(step).arg(differing).arg(where.x()).arg(where.y()).arg(where.width()).arg(where.height())));
        }
    }

    void combNeedlesAreAFewPixelsApartAtEveryZoom()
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

    void aRenameAColourOrALockRebuildsNoGeometry()
    {
        const model::CurveId id = doc->curveAt(0).id;
        view::CurvePathItem* item = itemOf(id);
        QVERIFY(item);
        const long long before = item->chunkBuilds();
        QSignalSpy geometry(doc.get(), &model::Document::geometryChanged);
        editor->renameCurve(id, QStringLiteral("Renamed"));
        model::CurveStyle style = doc->curve(id)->style;
        style.color = Qt::red;
        editor->setStyle(id, style);
        editor->setLocked(id, true);
        editor->setLocked(id, false);
        QCOMPARE(geometry.count(), 0);
        QCOMPARE(item->chunkBuilds(), before);
    }

    void oneTensionTickRebuildsEachChunkOnce()
    {
        const model::CurveId id = doc->curveAt(2).id;  // the cardinal spline
        view::CurvePathItem* item = itemOf(id);
        const long long before = item->chunkBuilds();
        QSignalSpy geometry(doc.get(), &model::Document::geometryChanged);
        QVERIFY(editor->setTension(id, 0.25));
        QCOMPARE(geometry.count(), 1);
        const int chunks = (doc->solved(id)->segmentCount() + view::CurvePathItem::segmentsPerChunk - 1) / view::CurvePathItem::segmentsPerChunk;
        QCOMPARE(item->chunkBuilds() - before, chunks);
    }

    void aDragStepOnALocalKindRebuildsOnlyItsChunks()
    {
        scene->setShowControlPolygon(true);
        scene->setShowComb(true);
        const model::CurveId id = doc->curveAt(0).id;  // 300 points: five chunks
        view::CurvePathItem* item = itemOf(id);
        auto drag = editor->beginPointDrag(id, {150});
        const long long before = item->chunkBuilds();
        drag->moveTo({Vec3(150, 3, 0)});
        QVERIFY(item->chunkBuilds() - before <= 2);  // segments 148..151 and the next one's lead
        QVERIFY(item->chunkBuilds() - before >= 1);
        drag->commit();
    }
};

QTEST_MAIN(CurveViewTest)
#include "tst_curve_view.moc"
