#pragma once
// Where the cursor snapped, CAD-style: a small mark of a fixed size in pixels whose shape says
// what it snapped to (a square for a point, a circled square for an end, an X for an
// intersection, a triangle for a midpoint, an hourglass for the nearest point), with its name.

#include "view/object_snap.h"

#include <QGraphicsItem>

namespace curves::view {

class SnapMarkItem final : public QGraphicsItem {
public:
    SnapMarkItem();
    enum { Type = SnapMarkItemType };
    [[nodiscard]] int type() const override { return Type; }

    void show(const SnapTarget& target);
    [[nodiscard]] SnapTarget::Kind kind() const noexcept { return m_kind; }

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    SnapTarget::Kind m_kind = SnapTarget::Kind::Point;
};

}  // namespace curves::view
