#pragma once
// The curve items held by group items of a few hundred consecutive rows each. Qt's scene visits
// every top-level item once a frame to clear its dirty flags, which at 100,000 curves cost more
// than the drag it repaints (2.7 ms a frame); with groups it visits the groups. A group's rows
// stay consecutive, so stacking the groups by their first row and the curves by their own row
// keeps the document's order.
// A group paints its curves itself (CurveLayer): Qt keeps bookkeeping for every item it paints
// (on Qt 6.4 a hash of its painted rectangle per view, 1.3 KB an item, made at its first paint,
// 0.5 s and 134 MB for 100,000 curves on this machine), so it paints a few hundred layers instead,
// and the curves are not even its children in Qt's sense (see CurveLayer).

#include <QGraphicsItem>

#include <vector>

class QGraphicsScene;

namespace curves::view {

class CurvePathItem;

// The item of a group. It owns its curves and draws them itself, in their stacking order: they
// are in no scene, so a repaint under it visits one item, not hundreds (Qt walks every child of
// an item it paints). A curve dense enough for a pixmap cache of its own is Qt's child instead,
// painted by Qt above the layer. Its bounds hold all its curves'.
class CurveLayer final : public QGraphicsItem {
public:
    CurveLayer();
    ~CurveLayer() override;  // and its curves
    CurveLayer(const CurveLayer&) = delete;
    CurveLayer& operator=(const CurveLayer&) = delete;
    [[nodiscard]] int type() const override;
    [[nodiscard]] QRectF boundingRect() const override { return m_bounds; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    // The curves it draws whose z lies strictly between zAbove and zBelow, in `exposed`.
    void paintCurves(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget, double zAbove, double zBelow);

    void adopt(CurvePathItem* curve);   // the layer's now: drawn by it, deleted with it
    void release(CurvePathItem* curve);  // the caller's again, in no scene
    std::vector<CurvePathItem*> releaseAbove(std::size_t keep);  // all but the lowest `keep`, by z
    // Its curves by z, bottom first.
    [[nodiscard]] const std::vector<CurvePathItem*>& curves() const;
    void restacked() noexcept { m_sorted = false; }  // a curve's z changed
    [[nodiscard]] bool paintsCurveItself() const;  // a visible curve Qt paints (cached)

    void hold(const QRectF& curveBounds);  // grows to hold a curve's bounds (only ever grows)
    void fitCurves();                      // the curves' bounds exactly, after some left

private:
    QRectF m_bounds;
    mutable std::vector<CurvePathItem*> m_curves;  // sorted when next read after a restack
    mutable bool m_sorted = true;
};

class CurveGroups {
public:
    explicit CurveGroups(QGraphicsScene& scene) : m_scene(scene) {}
    CurveGroups(const CurveGroups&) = delete;
    CurveGroups& operator=(const CurveGroups&) = delete;

    // Deletes every group with its items (a new document); then fill() takes the new items.
    void clear();
    // The items of rows 0, 1, ... in order, each with its z (its row) set, none in a scene yet:
    // grouped before the groups enter the scene, which is far cheaper than adding one by one.
    void fill(const std::vector<CurvePathItem*>& itemsInRowOrder);
    // An item for the new row `row` (the rows after it have moved down by one).
    void insert(int row, CurvePathItem* item);
    // The row `row` is going: its item leaves its group, the caller's to delete.
    void remove(int row, CurvePathItem* item);
    // The item of row `from` is now at row `to`.
    void move(int from, int to, CurvePathItem* item);
    // A layer Qt visits costs it a little even when a drag's backdrop paints it (45 layers of
    // 256 rows under a drag's repaint at zoom-to-fit of 1e5 curves: 0.045 ms a step against a
    // lone curve's 0.031; of 1024 rows, 0.035), while a repaint without the backdrop costs the
    // curves it draws, whatever their layers (0.32 ms either way).
    static constexpr int filledRows = 1024;  // a group's rows when the items come all at once or at the end
    static constexpr int largestRows = 4096;  // a group that grows past this by insertions is split

    [[nodiscard]] int groupCount() const noexcept { return int(m_groups.size()); }
    [[nodiscard]] const CurveLayer* group(int g) const { return m_groups[std::size_t(g)].item; }
    // The curves of `sceneRect` whose z (their row) lies strictly between zAbove and zBelow, in
    // stacking order, as their layers draw them (a drag's backdrop: view/drag_backdrop.h).
    void paintCurves(QPainter* painter, const QRectF& sceneRect, double zAbove, double zBelow) const;
    // Whether a visible curve is painted by Qt itself (a dense, cached one).
    [[nodiscard]] bool anyPaintsItself() const;

private:
    struct Group {
        CurveLayer* item = nullptr;
        int rows = 0;
    };
    // The group holding row `row`, and that group's first row.
    struct Place {
        std::size_t group;
        int first;
    };
    [[nodiscard]] Place placeOf(int row) const;
    // Where a new row `row` goes: the group of the row before it, split first when it is large.
    [[nodiscard]] std::size_t groupForNew(int row);
    std::size_t newGroup(std::size_t at);
    void split(std::size_t g);
    void dropIfEmpty(std::size_t g);
    void restackGroups(std::size_t from);  // z = first row, from group `from` on

    QGraphicsScene& m_scene;
    std::vector<Group> m_groups;
};

}  // namespace curves::view
