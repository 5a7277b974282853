#include "view/snap_mark_item.h"

#include <QPainter>

namespace curves::view {

SnapMarkItem::SnapMarkItem()
{
    setFlag(ItemIgnoresTransformations);  // pixels at every zoom
    setZValue(1e6 + 3);
    setVisible(false);
}

void SnapMarkItem::show(const SnapTarget& target)
{
    m_kind = target.kind;
    setPos(target.scene);
    setVisible(true);
    update();
}

QRectF SnapMarkItem::boundingRect() const
{
    return QRectF(-9, -9, 110, 18);
}

void SnapMarkItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    using Kind = SnapTarget::Kind;
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setPen(QPen(QColor(230, 120, 0), 1.8));
    painter->setBrush(Qt::NoBrush);
    const double r = 6.0;
    switch (m_kind) {
    case Kind::End:
        painter->drawEllipse(QPointF(0, 0), r + 2, r + 2);
        [[fallthrough]];
    case Kind::Point: painter->drawRect(QRectF(-r / 1.4, -r / 1.4, 2 * r / 1.4, 2 * r / 1.4)); break;
    case Kind::Intersection:
        painter->drawLine(QPointF(-r, -r), QPointF(r, r));
        painter->drawLine(QPointF(-r, r), QPointF(r, -r));
        break;
    case Kind::Middle: painter->drawPolygon(QPolygonF({QPointF(0, -r), QPointF(r, r * 0.8), QPointF(-r, r * 0.8)})); break;
    case Kind::Nearest:
        painter->drawPolygon(QPolygonF({QPointF(-r, -r), QPointF(r, -r), QPointF(-r, r), QPointF(r, r)}));
        break;
    }
    painter->setPen(QColor(160, 80, 0));
    painter->drawText(QPointF(r + 5, 4), snapKindName(m_kind));
}

}  // namespace curves::view
