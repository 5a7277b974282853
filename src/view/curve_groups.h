#pragma once
// The curve items as children of group items of a few hundred consecutive rows each. Qt's scene
// visits every top-level item once a frame to clear its dirty flags, which at 100,000 curves cost
// more than the drag it repaints (2.7 ms a frame); under groups it visits the groups and the
// children of the one group that changed. A group's rows stay consecutive, so stacking the groups
// by their first row and the children by their own row keeps the document's order.
// A group paints its curves itself (CurveLayer): Qt keeps bookkeeping for every item it paints
// (on Qt 6.4 a hash of its painted rectangle per view, 1.3 KB an item, made at its first paint,
// 0.5 s and 134 MB for 100,000 curves on this machine), so it paints a few hundred layers instead.

#include <QGraphicsItem>

#include <vector>

class QGraphicsScene;

namespace curves::view {

// The item of a group: its bounds hold its children's, and it draws the children that say they
// are drawn by it (ItemHasNoContents: Qt does not paint them), in their stacking order.
class CurveLayer final : public QGraphicsItem {
public:
    CurveLayer();
    [[nodiscard]] int type() const override;
    [[nodiscard]] QRectF boundingRect() const override { return m_bounds; }
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    // The children it draws whose z lies strictly between zAbove and zBelow, in `exposed`.
    void paintChildren(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget, double zAbove, double zBelow);
    void hold(const QRectF& childBounds);  // grows to hold a child's bounds (only ever grows)
    void fitChildren();                    // the children's bounds exactly, after some left

private:
    QRectF m_bounds;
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
    void fill(const std::vector<QGraphicsItem*>& itemsInRowOrder);
    // An item for the new row `row` (the rows after it have moved down by one).
    void insert(int row, QGraphicsItem* item);
    // The row `row` is gone (its item already deleted).
    void remove(int row);
    // The item of row `from` is now at row `to`.
    void move(int from, int to, QGraphicsItem* item);
    [[nodiscard]] int groupCount() const noexcept { return int(m_groups.size()); }
    // The curves of `sceneRect` whose z (their row) lies strictly between zAbove and zBelow, in
    // stacking order, as their layers draw them (a drag's backdrop: view/drag_backdrop.h).
    void paintCurves(QPainter* painter, const QRectF& sceneRect, double zAbove, double zBelow) const;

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
