#include "view/handle_style.h"

#include "engine/bezier_nodes.h"

#include <QPainter>
#include <QPolygonF>

namespace curves::view::handle_style {

void drawPointMark(QPainter& painter, const engine::CurveSpec& spec, std::size_t i, const QPointF& centre, double size)
{
    const QRectF square(centre.x() - size, centre.y() - size, 2 * size, 2 * size);
    const engine::NodeType type = engine::nodeTypeAt(spec, static_cast<int>(i));
    if (spec.kind != engine::CurveKind::Bezier || type == engine::NodeType::Smooth) {
        painter.drawRect(square);
        return;
    }
    if (type == engine::NodeType::Corner) {
        const double d = size * 1.3;  // a diamond of about the square's area
        painter.drawPolygon(QPolygonF({centre + QPointF(0, -d), centre + QPointF(d, 0), centre + QPointF(0, d), centre + QPointF(-d, 0)}));
        return;
    }
    painter.drawRect(square);
    const QBrush fill = painter.brush();
    painter.setBrush(painter.pen().color());
    painter.drawEllipse(centre, size * 0.35, size * 0.35);
    painter.setBrush(fill);
}

}  // namespace curves::view::handle_style
