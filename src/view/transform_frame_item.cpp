#include "view/transform_frame_item.h"

#include <QFontMetricsF>
#include <QPainter>

namespace curves::view {

namespace {

const QColor frameColor(0, 120, 215);

QPen cosmeticPen(const QColor& color, double width, Qt::PenStyle style = Qt::SolidLine)
{
    QPen pen(color, width, style);
    pen.setCosmetic(true);
    return pen;
}

}  // namespace

TransformFrameItem::TransformFrameItem()
{
    setZValue(1.5e6);  // over the curves and handles, under the rubber band
    setVisible(false);
}

void TransformFrameItem::setFrame(std::optional<QRectF> frame)
{
    prepareGeometryChange();
    m_frame = frame;
    setVisible(m_frame.has_value());
    update();
}

void TransformFrameItem::setPreview(QPainterPath shapes, QString label, const QPointF& at)
{
    prepareGeometryChange();
    m_preview = std::move(shapes);
    m_label = std::move(label);
    m_labelAt = at;
    update();
}

void TransformFrameItem::clearPreview()
{
    setPreview({}, {}, {});
}

void TransformFrameItem::setHotGrip(Grip grip)
{
    if (grip != m_hot) {
        m_hot = grip;
        update();
    }
}

void TransformFrameItem::setPixelSize(double sceneUnitsPerPixel)
{
    prepareGeometryChange();
    m_pixel = sceneUnitsPerPixel;
}

QRectF TransformFrameItem::boundingRect() const
{
    if (!m_frame)
        return {};
    const double reach = (rotateKnobPixels + gripPixels + 4.0) * m_pixel;
    QRectF r = m_frame->adjusted(-reach, -reach, reach, reach);
    if (!m_preview.isEmpty())
        r = r.united(m_preview.boundingRect().adjusted(-m_pixel, -m_pixel, m_pixel, m_pixel));
    if (!m_label.isEmpty())
        r = r.united(QRectF(m_labelAt, QSizeF(400 * m_pixel, 40 * m_pixel)).translated(0, -40 * m_pixel));
    return r;
}

void TransformFrameItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    if (!m_frame)
        return;
    painter->setRenderHint(QPainter::Antialiasing, true);
    if (!m_preview.isEmpty()) {
        painter->setPen(cosmeticPen(QColor(0, 120, 215, 170), 1.5, Qt::DashLine));
        painter->setBrush(Qt::NoBrush);
        painter->drawPath(m_preview);
    }
    const QRectF& f = *m_frame;
    painter->setPen(cosmeticPen(frameColor, 1.0, Qt::DashLine));
    painter->setBrush(Qt::NoBrush);
    painter->drawRect(f);
    const QPointF knob = gripPosition(f, Grip::Rotate, m_pixel);
    painter->setPen(cosmeticPen(frameColor, 1.0));
    painter->drawLine(QPointF(f.center().x(), f.top()), knob);
    const double r = gripPixels * 0.75 * m_pixel;
    for (Grip g : {Grip::Rotate, Grip::TopLeft, Grip::TopRight, Grip::BottomRight, Grip::BottomLeft, Grip::Top, Grip::Right,
                   Grip::Bottom, Grip::Left}) {
        const QPointF at = gripPosition(f, g, m_pixel);
        painter->setBrush(g == m_hot ? frameColor : QColor(Qt::white));
        if (g == Grip::Rotate)
            painter->drawEllipse(at, r * 1.2, r * 1.2);
        else
            painter->drawRect(QRectF(at.x() - r, at.y() - r, 2 * r, 2 * r));
    }
    // the centre, which rotation turns about
    const double c = 5 * m_pixel;
    painter->drawLine(f.center() - QPointF(c, 0), f.center() + QPointF(c, 0));
    painter->drawLine(f.center() - QPointF(0, c), f.center() + QPointF(0, c));
    if (!m_label.isEmpty()) {
        painter->save();
        painter->translate(m_labelAt);
        painter->scale(m_pixel, m_pixel);  // text in pixels
        QFont font = painter->font();
        font.setPointSizeF(9.0);
        painter->setFont(font);
        const QRectF box = QFontMetricsF(font).boundingRect(m_label).adjusted(-4, -2, 4, 2).translated(14, -14);
        painter->setPen(Qt::NoPen);
        painter->setBrush(QColor(255, 255, 255, 220));
        painter->drawRect(box);
        painter->setPen(frameColor.darker(140));
        painter->drawText(box, Qt::AlignCenter, m_label);
        painter->restore();
    }
}

}  // namespace curves::view
