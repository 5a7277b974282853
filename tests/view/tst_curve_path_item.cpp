// A curve item observes the document exactly: a rename, a colour or a lock rebuilds no geometry;
// one tension tick rebuilds each chunk once; a drag step on a local kind rebuilds only the chunks
// it touched, with the control polygon and comb shown.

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
};

QTEST_MAIN(CurvePathItemTest)
#include "tst_curve_path_item.moc"
