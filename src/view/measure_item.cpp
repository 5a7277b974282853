#include "view/measure_item.h"

#include <QFontMetricsF>
#include <QPainter>

namespace curves::view {

namespace {
const QColor measureColor(0, 110, 200);
}  // namespace

MeasureItem::MeasureItem()
{
    setZValue(1e6 + 1);  // above the handles: it is what the user is looking at
    setVisible(false);
}

void MeasureItem::setReadout(Readout shape)
{
    prepareGeometryChange();
    m_readout = std::move(shape);
    setVisible(true);
    update();
}

void MeasureItem::clear()
{
    prepareGeometryChange();
    m_readout = {};
    setVisible(false);
}

void MeasureItem::setPixelSize(double sceneUnitsPerPixel)
{
    prepareGeometryChange();
    m_pixel = sceneUnitsPerPixel;
}

// Not emptied while hidden: every change of it goes through prepareGeometryChange(), which the
// scene's BSP index relies on (a showing item would otherwise keep the index's empty rectangle).
QRectF MeasureItem::boundingRect() const
{
    QRectF r = QRectF(m_readout.from, m_readout.to).normalized();
    r = r.united(m_readout.arc.controlPointRect()).united(m_readout.circle.controlPointRect());
    const double pad = 260.0 * m_pixel;  // the read-out beside the line, in pixels
    return r.adjusted(-pad, -pad, pad, pad);
}

void MeasureItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setBrush(Qt::NoBrush);
    QPen faint(QColor(0, 110, 200, 110), 1.0, Qt::DashLine);
    faint.setCosmetic(true);
    painter->setPen(faint);
    painter->drawPath(m_readout.circle);
    QPen arc(QColor(0, 160, 90), 3.0);
    arc.setCosmetic(true);
    painter->setPen(arc);
    painter->drawPath(m_readout.arc);
    QPen line(measureColor, 1.5, m_readout.complete ? Qt::SolidLine : Qt::DashLine);
    line.setCosmetic(true);
    painter->setPen(line);
    painter->drawLine(m_readout.from, m_readout.to);
    // end marks and text in pixels, upright
    const QTransform toDevice = painter->worldTransform();
    painter->save();
    painter->resetTransform();
    const QPointF a = toDevice.map(m_readout.from), b = toDevice.map(m_readout.to);
    QPen marks(measureColor, 1.5);
    painter->setPen(marks);
    for (const QPointF& p : {a, b}) {
        painter->drawLine(p + QPointF(-5, 0), p + QPointF(5, 0));
        painter->drawLine(p + QPointF(0, -5), p + QPointF(0, 5));
    }
    if (!m_readout.lines.isEmpty()) {
        const QFontMetricsF metrics(painter->font());
        const double height = metrics.height();
        double width = 0.0;
        for (const QString& l : m_readout.lines)
            width = std::max(width, metrics.horizontalAdvance(l));
        const QPointF at = 0.5 * (a + b) + QPointF(10, 10);
        const QRectF box(at, QSizeF(width + 10, height * double(m_readout.lines.size()) + 6));
        painter->setPen(QColor(0, 110, 200, 160));
        painter->setBrush(QColor(255, 255, 255, 225));
        painter->drawRoundedRect(box, 3, 3);
        painter->setPen(QColor(20, 40, 70));
        for (int i = 0; i < m_readout.lines.size(); ++i)
            painter->drawText(QPointF(box.left() + 5, box.top() + 3 + metrics.ascent() + height * i), m_readout.lines[i]);
    }
    painter->restore();
}

}  // namespace curves::view
