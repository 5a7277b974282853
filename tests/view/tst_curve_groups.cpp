// The curve items live under group items of consecutive rows (view/curve_groups.h): through
// every insertion, removal, reordering, undo and new document the scene stacks the curves in
// the document's row order, every curve has exactly one item, and the scene's top level holds a
// few hundred groups at most, not an item a curve. A click still finds the curve under it, and
// what the canvas shows after an edit equals a fresh paint (groups draw their curves).

#include "support/view_support.h"

#include <QRandomGenerator>
#include <QScreen>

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
    // The curves' ids in the scene's stacking order, bottom first.
    static std::vector<model::CurveId> stacked(const view::CurveScene& scene)
    {
        std::vector<model::CurveId> ids;
        const QList<QGraphicsItem*> items = scene.items(Qt::AscendingOrder);
        for (QGraphicsItem* item : items)
            if (const auto* c = qgraphicsitem_cast<const view::CurvePathItem*>(item))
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
        const QList<QGraphicsItem*> items = scene.items();
        for (const QGraphicsItem* item : items) {
            if (item->parentItem() || item->childItems().isEmpty())
                continue;
            std::vector<int> rowsOfChildren;
            const QList<QGraphicsItem*> children = item->childItems();
            for (const QGraphicsItem* child : children)
                if (const auto* c = qgraphicsitem_cast<const view::CurvePathItem*>(child))
                    rowsOfChildren.push_back(doc.rowOf(c->curveId()));
            std::sort(rowsOfChildren.begin(), rowsOfChildren.end());
            if (rowsOfChildren.empty() || rowsOfChildren.back() - rowsOfChildren.front() + 1 != int(rowsOfChildren.size()))
                return false;
            runs.emplace_back(rowsOfChildren.front(), rowsOfChildren.back());
        }
        std::sort(runs.begin(), runs.end());
        for (std::size_t k = 1; k < runs.size(); ++k)
            if (runs[k].first <= runs[k - 1].second)
                return false;
        return true;
    }
    static qsizetype largestGroup(const view::CurveScene& scene)
    {
        qsizetype largest = 0;
        const QList<QGraphicsItem*> items = scene.items();
        for (const QGraphicsItem* item : items)
            if (!item->parentItem())
                largest = std::max(largest, item->childItems().size());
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
        QVERIFY2(largestGroup(*canvas.scene) <= 1025, qPrintable(QString::number(largestGroup(*canvas.scene))));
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
        for (int i = 0; i < 256; ++i)
            first.push_back(smallCurve(i));
        canvas.editor.addCurves(std::move(first), QStringLiteral("Import"));
        for (int k = 0; canvas.doc.curveCount() < 3 + 1024; ++k)  // one group grows to 1024
            canvas.editor.addCurve(smallCurve(k), 100);
        for (int k = 0; k < 40; ++k) {
            const int from = (k * 97) % canvas.doc.curveCount(), to = (k * 389 + 500) % canvas.doc.curveCount();
            QVERIFY(canvas.editor.moveCurve(canvas.doc.curveAt(from).id, to));
        }
        for (int row = 0; row < canvas.doc.curveCount(); row += 37)
            canvas.editor.addCurve(smallCurve(row), row);
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
        QVERIFY(groupsHoldConsecutiveRows(*canvas.scene, canvas.doc));
    }

    void aNewDocumentRegroupsAndClicksFindTheCurve()
    {
        test::Canvas canvas;
        canvas.doc.reset(smallCurves(2000));
        QCOMPARE(stacked(*canvas.scene), rows(canvas.doc));
        QVERIFY(topLevelItems(*canvas.scene) < 30);
        // the curve under a point of it is found through its group
        const model::CurveData& c = canvas.doc.curveAt(1234);
        const QPointF onIt = canvas.scene->projection().toScene(c.spec.points[1]);
        bool found = false;
        const QList<QGraphicsItem*> items = canvas.scene->items(onIt);
        for (QGraphicsItem* item : items)
            if (const auto* path = qgraphicsitem_cast<const view::CurvePathItem*>(item))
                found = found || path->curveId() == c.id;
        QVERIFY(found);
        canvas.doc.reset(model::Project{});
        QCOMPARE(stacked(*canvas.scene).size(), std::size_t(0));
    }
};

QTEST_MAIN(CurveGroupsTest)
#include "tst_curve_groups.moc"
