// The curve items live under group items of consecutive rows (view/curve_groups.h): through
// every insertion, removal, reordering, undo and new document the scene stacks the curves in
// the document's row order, every curve has exactly one item, and the scene's top level holds a
// few hundred groups at most, not an item a curve. A click still finds the curve under it, and
// what the canvas shows after an edit equals a fresh paint (groups draw their curves).

#include "support/view_support.h"

#include <QRandomGenerator>
#include <QScreen>

#include <cmath>
#include <numeric>

using namespace curves;
using engine::Vec3;

namespace {

model::CurveData smallCurve(int i)
{
    const double x = 30.0 * (i % 40), y = 30.0 * (i / 40);
    return test::makeCurve(engine::CurveKind::CatmullRom, {Vec3(x, y, 0), Vec3(x + 8, y + 5, 0), Vec3(x + 16, y, 0)},
                           QStringLiteral("c%1").arg(i));
}

model::Project smallCurves(int count)
{
    model::Project p;
    for (int i = 0; i < count; ++i)
        p.curves.push_back(smallCurve(i));
    return p;
}

}  // namespace

class CurveGroupsTest final : public QObject {
    Q_OBJECT

private:
    // The curves' ids in the scene's stacking order, bottom first: the layers as Qt stacks
    // them, each with its curves in the order it draws them.
    static std::vector<model::CurveId> stacked(const view::CurveScene& scene)
    {
        std::vector<model::CurveId> ids;
        const QList<QGraphicsItem*> items = scene.items(Qt::AscendingOrder);
        for (QGraphicsItem* item : items)
            if (item->type() == view::CurveLayerType)
                for (const view::CurvePathItem* c : static_cast<const view::CurveLayer*>(item)->curves())
                    ids.push_back(c->curveId());
        return ids;
    }
    static std::vector<model::CurveId> rows(const model::Document& doc)
    {
        std::vector<model::CurveId> ids;
        for (const model::CurveData& c : doc.project().curves)
            ids.push_back(c.id);
        return ids;
    }
    static int topLevelItems(const view::CurveScene& scene)
    {
        int n = 0;
        const QList<QGraphicsItem*> items = scene.items();
        for (const QGraphicsItem* item : items)
            n += item->parentItem() == nullptr;
        return n;
    }
    // Every group holds a run of consecutive rows, and the groups do not overlap.
    static bool groupsHoldConsecutiveRows(const view::CurveScene& scene, const model::Document& doc)
    {
        std::vector<std::pair<int, int>> runs;
        for (int g = 0; g < scene.groups().groupCount(); ++g) {
            std::vector<int> rowsOfCurves;
            for (const view::CurvePathItem* c : scene.groups().group(g)->curves())
                rowsOfCurves.push_back(doc.rowOf(c->curveId()));
            std::sort(rowsOfCurves.begin(), rowsOfCurves.end());
            if (rowsOfCurves.empty() || rowsOfCurves.back() - rowsOfCurves.front() + 1 != int(rowsOfCurves.size()))
                return false;
            runs.emplace_back(rowsOfCurves.front(), rowsOfCurves.back());
        }
        std::sort(runs.begin(), runs.end());
        for (std::size_t k = 1; k < runs.size(); ++k)
            if (runs[k].first <= runs[k - 1].second)
                return false;
        return true;
    }
    static std::size_t largestGroup(const view::CurveScene& scene)
    {
        std::size_t largest = 0;
        for (int g = 0; g < scene.groups().groupCount(); ++g)
            largest = std::max(largest, scene.groups().group(g)->curves().size());
        return largest;
    }

    // What the viewport shows now (the backing store, with whatever partial repaints left in
    // it), and what a full paint of it shows.
    static QImage shown(view::CurveView& view)
    {
        const QPoint at = view.viewport()->mapTo(view.window(), QPoint(0, 0));
        const QSize size = view.viewport()->size();
        return view.screen()->grabWindow(view.window()->winId(), at.x(), at.y(), size.width(), size.height()).toImage()
            .convertToFormat(QImage::Format_RGB32);
    }
    static QImage paintedAfresh(view::CurveView& view)
    {
        return view.viewport()->grab().toImage().convertToFormat(QImage::Format_RGB32);
    }
    static int differingPixels(const QImage& a, const QImage& b)
    {
        if (a.size() != b.size())
            return -1;
        int n = 0;
        for (int y = 0; y < a.height(); ++y)
            for (int x = 0; x < a.width(); ++x)
                n += a.pixel(x, y) != b.pixel(x, y);
        return n;
    }

private slots:
    // Groups draw their curves (Qt paints the group, not each curve): every change repaints
    // where the curve was and is, so what is shown after it equals a fresh paint.
    void repaintsAfterEditsEqualAFreshPaint()
    {
        test::Canvas canvas;
        canvas.doc.reset(smallCurves(600));
        canvas.view->zoomToFit();
        QTest::qWait(50);
        const auto settledMatches = [&](const char* step) {
            QCoreApplication::processEvents();
            QTest::qWait(20);
            const int differ = differingPixels(shown(*canvas.view), paintedAfresh(*canvas.view));
            if (differ != 0)
                qWarning("%s: %d pixels differ from a fresh paint", step, differ);
            return differ == 0;
        };
        QVERIFY(settledMatches("opened"));
        canvas.selection.setCurrentCurve(canvas.doc.curveAt(300).id);
        QVERIFY(settledMatches("made current"));
        // edits of a curve that is not the current one: no handles repaint round it
        const model::CurveId other = canvas.doc.curveAt(200).id;
        canvas.editor.setPointCoordinates(other, 1, canvas.doc.curve(other)->spec.points[1] + Vec3(40, 25, 0));
        QVERIFY(settledMatches("a point moved far"));
        canvas.doc.undoStack().undo();
        QVERIFY(settledMatches("undone"));
        model::CurveStyle style = canvas.doc.curve(other)->style;
        style.color = QColor(200, 30, 200);
        style.width = 3.0;
        canvas.editor.setStyle(other, style);
        QVERIFY(settledMatches("restyled"));
        canvas.editor.setVisible(other, false);
        QVERIFY(settledMatches("hidden"));
        canvas.doc.undoStack().undo();
        QVERIFY(settledMatches("shown again"));
        canvas.editor.removeCurves({canvas.doc.curveAt(301).id});
        QVERIFY(settledMatches("another removed"));
        canvas.editor.moveCurve(canvas.doc.curveAt(10).id, 500);
        QVERIFY(settledMatches("a curve restacked"));
        canvas.doc.undoStack().undo();
        canvas.doc.undoStack().undo();
        QVERIFY(settledMatches("both undone"));
    }

    // Curves are in no scene: their layer draws them, and Qt walks a handful of layers a frame,
    // not their hundreds of curves. A curve dense enough for a pixmap cache is the layer's child,
    // painted by Qt; it moves between the two as it grows past the threshold and shrinks back.
    void aDenseCurveIsQtsChildTheOthersAreInNoScene()
    {
        test::Canvas canvas;
        canvas.doc.reset(smallCurves(600));
        QCOMPARE(canvas.itemOf(canvas.doc.curveAt(300).id)->scene(), nullptr);
        QVERIFY(canvas.scene->items().size() < 40);
        std::vector<Vec3> wavy;
        for (int k = 0; k < view::CurvePathItem::cachedSegments + 2; ++k)
            wavy.push_back(Vec3(0.3 * k, 200.0 + 20.0 * std::sin(0.05 * k), 0));
        canvas.editor.addCurve(test::makeCurve(engine::CurveKind::CatmullRom, wavy, QStringLiteral("dense")), 300);
        const model::CurveId dense = canvas.doc.curveAt(300).id;
        view::CurvePathItem* item = canvas.itemOf(dense);
        QVERIFY(!item->drawnByLayer());
        QCOMPARE(item->scene(), canvas.scene.get());
        QVERIFY(item->parentItem() && item->parentItem()->type() == view::CurveLayerType);
        QVERIFY(canvas.scene->groups().anyPaintsItself());
        QVERIFY(groupsHoldConsecutiveRows(*canvas.scene, canvas.doc));
        std::vector<int> most(wavy.size() - 10);
        std::iota(most.begin(), most.end(), 5);
        canvas.view->zoomToFit();
        const auto showsAFreshPaint = [&] {
            QCoreApplication::processEvents();
            QTest::qWait(20);
            return differingPixels(shown(*canvas.view), paintedAfresh(*canvas.view)) == 0;
        };
        QVERIFY(showsAFreshPaint());
        QVERIFY(canvas.editor.deletePoints(dense, most));  // sparse again: its layer draws it
        QVERIFY(item->drawnByLayer());
        QCOMPARE(item->scene(), nullptr);
        QVERIFY(!canvas.scene->groups().anyPaintsItself());
        QVERIFY(showsAFreshPaint());
        canvas.doc.undoStack().undo();
        QCOMPARE(item->scene(), canvas.scene.get());
        QVERIFY(showsAFreshPaint());
        canvas.editor.setVisible(dense, false);
        QVERIFY(!canvas.scene->groups().anyPaintsItself());  // a hidden one paints nothing
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
    }

    void stackingFollowsTheRowsThroughEveryEdit()
    {
        test::Canvas canvas;
        std::vector<model::CurveData> many;
        for (int i = 0; i < 3000; ++i)
            many.push_back(smallCurve(i));
        canvas.editor.addCurves(std::move(many), QStringLiteral("Import"));
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
        QVERIFY2(topLevelItems(*canvas.scene) < 40, qPrintable(QString::number(topLevelItems(*canvas.scene))));

        // insertions at the front, in the middle (growing groups until they split) and the end
        QRandomGenerator rng(14);
        for (int k = 0; k < 3000; ++k) {
            const int row = k % 3 == 0 ? 0 : k % 3 == 1 ? 1234 : canvas.doc.curveCount();
            canvas.editor.addCurve(smallCurve(k), row);
        }
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
        QVERIFY(topLevelItems(*canvas.scene) < 60);
        QVERIFY2(largestGroup(*canvas.scene) <= std::size_t(view::CurveGroups::largestRows) + 1, qPrintable(QString::number(qulonglong(largestGroup(*canvas.scene)))));
        // moves up and down, removals, then undo of all of it
        for (int k = 0; k < 300; ++k) {
            const int n = canvas.doc.curveCount();
            const model::CurveId id = canvas.doc.curveAt(int(rng.bounded(n))).id;
            QVERIFY(canvas.editor.moveCurve(id, int(rng.bounded(n))));
        }
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
        QVERIFY(groupsHoldConsecutiveRows(*canvas.scene, canvas.doc));
        std::vector<model::CurveId> gone;
        for (int k = 0; k < 800; ++k)
            gone.push_back(canvas.doc.curveAt(int(rng.bounded(canvas.doc.curveCount() - 3)) + 3).id);
        std::sort(gone.begin(), gone.end());
        gone.erase(std::unique(gone.begin(), gone.end()), gone.end());
        canvas.editor.removeCurves(gone);
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
        QVERIFY(groupsHoldConsecutiveRows(*canvas.scene, canvas.doc));
        while (canvas.doc.undoStack().canUndo())
            canvas.doc.undoStack().undo();
        QCOMPARE(canvas.doc.curveCount(), 3);
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
        QVERIFY(topLevelItems(*canvas.scene) < 20);  // emptied groups are gone
        while (canvas.doc.undoStack().canRedo())
            canvas.doc.undoStack().redo();
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
    }

    // A move into a full group splits it while the moved item is still somewhere: the rows of
    // every group must still add up, or later insertions land a row off at group boundaries.
    void movesIntoAFullGroupKeepTheCounts()
    {
        test::Canvas canvas;
        std::vector<model::CurveData> first;
        for (int i = 0; i < view::CurveGroups::filledRows; ++i)
            first.push_back(smallCurve(i));
        canvas.editor.addCurves(std::move(first), QStringLiteral("Import"));
        for (int k = 0; canvas.doc.curveCount() < 3 + view::CurveGroups::largestRows; ++k)  // one group grows to the most
            canvas.editor.addCurve(smallCurve(k), 100);
        for (int k = 0; k < 40; ++k) {
            const int from = (k * 97) % canvas.doc.curveCount(), to = (k * 389 + 500) % canvas.doc.curveCount();
            QVERIFY(canvas.editor.moveCurve(canvas.doc.curveAt(from).id, to));
        }
        for (int row = 0; row < canvas.doc.curveCount(); row += 37)
            canvas.editor.addCurve(smallCurve(row), row);
        QVERIFY(canvas.scene->groups().groupCount() >= 3);  // the full one was split
        QVERIFY(largestGroup(*canvas.scene) <= std::size_t(view::CurveGroups::largestRows));
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
        QVERIFY(groupsHoldConsecutiveRows(*canvas.scene, canvas.doc));
    }

    void aNewDocumentRegroupsAndClicksFindTheCurve()
    {
        test::Canvas canvas;
        canvas.doc.reset(smallCurves(2000));
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
        QVERIFY(topLevelItems(*canvas.scene) < 30);
        // a click on a curve makes it current (the scene finds it in the document, not among items)
        const model::CurveData& c = canvas.doc.curveAt(1234);
        const QPointF onIt = canvas.scene->projection().toScene(c.spec.points[1]);
        canvas.view->centerOn(onIt);
        QTest::mouseClick(canvas.view->viewport(), Qt::LeftButton, {}, canvas.view->mapFromScene(onIt));
        QCOMPARE(canvas.selection.currentCurve(), c.id);
        canvas.doc.reset(model::Project{});
        QCOMPARE(stacked(*canvas.scene).size(), std::size_t(0));
    }
};

QTEST_MAIN(CurveGroupsTest)
#include "tst_curve_groups.moc"
