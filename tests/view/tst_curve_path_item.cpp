// A curve item observes the document exactly: a rename, a colour or a lock rebuilds no geometry;
// one tension tick rebuilds each chunk once; a drag step on a local kind rebuilds only the chunks
// it touched, with the control polygon and comb shown; a stroke of a few pixels is as wide where
// the segments are smaller than pixels (drawn flattened) as where they are long.

#include "model/point_drag.h"
#include "support/view_support.h"

#include <QSignalSpy>

using namespace curves;
using engine::CurveKind;
using engine::Vec3;

class CurvePathItemTest final : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<curves::test::Canvas> canvas;

private slots:
    void init() { canvas = std::make_unique<curves::test::Canvas>(); }
    void cleanup() { canvas.reset(); }

    void aRenameAColourOrALockRebuildsNoGeometry()
    {
        const model::CurveId id = canvas->doc.curveAt(0).id;
        view::CurvePathItem* item = canvas->itemOf(id);
        QVERIFY(item);
        const long long before = item->chunkBuilds();
        QSignalSpy geometry(&canvas->doc, &model::Document::geometryChanged);
        canvas->editor.renameCurve(id, QStringLiteral("Renamed"));
        model::CurveStyle style = canvas->doc.curve(id)->style;
        style.color = Qt::red;
        canvas->editor.setStyle(id, style);
        canvas->editor.setLocked(id, true);
        canvas->editor.setLocked(id, false);
        QCOMPARE(geometry.count(), 0);
        QCOMPARE(item->chunkBuilds(), before);
    }

    void oneTensionTickRebuildsEachChunkOnce()
    {
        const model::CurveId id = canvas->doc.curveAt(2).id;  // the cardinal spline
        view::CurvePathItem* item = canvas->itemOf(id);
        const long long before = item->chunkBuilds();
        QSignalSpy geometry(&canvas->doc, &model::Document::geometryChanged);
        QVERIFY(canvas->editor.setTension(id, 0.25));
        QCOMPARE(geometry.count(), 1);
        const int chunks = (canvas->doc.solved(id)->segmentCount() + item->segmentsPerChunk() - 1) / item->segmentsPerChunk();
        QCOMPARE(item->chunkBuilds() - before, chunks);
    }

    void aDragStepOnALocalKindRebuildsOnlyItsChunks()
    {
        canvas->scene->setShowControlPolygon(true);
        canvas->scene->setShowComb(true);
        const model::CurveId id = canvas->doc.curveAt(0).id;  // 300 points: nineteen chunks
        view::CurvePathItem* item = canvas->itemOf(id);
        auto drag = canvas->editor.beginPointDrag(id, {150});
        const long long before = item->chunkBuilds();
        drag->moveTo({Vec3(150, 3, 0)});
        QVERIFY(item->chunkBuilds() - before <= 2);  // segments 148..151 and the next one's lead
        QVERIFY(item->chunkBuilds() - before >= 1);
        QVERIFY(drag->commit());
        QCOMPARE(canvas->doc.undoStack().count(), 1);
    }

    void aStrokeIsAsWideWhereItsSegmentsAreDense()
    {
        std::vector<Vec3> dense;
        for (int i = 0; i <= 1200; ++i)  // a tenth of a unit apart: well under a pixel each
            dense.push_back(Vec3(0.1 * i, 10, 0));
        model::Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::CatmullRom, dense, QStringLiteral("Dense")));
        p.curves.push_back(curves::test::makeCurve(CurveKind::CatmullRom, {Vec3(0, -10, 0), Vec3(60, -10, 0), Vec3(120, -10, 0)}, QStringLiteral("Sparse")));
        canvas->doc.reset(p);
        canvas->selection.setCurrentCurve({});
        canvas->view->zoomToFit();
        const double pixel = 1.0 / canvas->view->transform().m11();
        for (int row = 0; row < 2; ++row) {  // 2.6 pixels wide: a cosmetic stroke wider than two
            model::CurveStyle style = canvas->doc.curveAt(row).style;
            style.width = 2.6 * pixel;
            canvas->editor.setStyle(canvas->doc.curveAt(row).id, style);
        }
        const QImage image = canvas->view->viewport()->grab().toImage();
        auto inkedRows = [&](double y) {  // in the column at x = 60
            const QPoint at = canvas->view->mapFromScene(QPointF(60, -y));
            int n = 0;
            for (int dy = -8; dy <= 8; ++dy) {
                const QColor c = image.pixelColor(at.x(), at.y() + dy);
                n += (c.blue() > c.red() + 40) ? 1 : 0;  // the stroke's blue, not the grid's grey
            }
            return n;
        };
        const int sparse = inkedRows(-10), thick = inkedRows(10);
        QVERIFY2(sparse >= 2, qPrintable(QString::number(sparse)));
        QVERIFY2(std::abs(thick - sparse) <= 1, qPrintable(QStringLiteral("%1 against %2").arg(thick).arg(sparse)));
    }
};

QTEST_MAIN(CurvePathItemTest)
#include "tst_curve_path_item.moc"
