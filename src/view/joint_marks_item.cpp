#include "view/joint_marks_item.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>

namespace curves::view {

JointMarksItem::JointMarksItem(const model::Document& document, const Projection& view) : m_document(document), m_view(&view)
{
    setFlag(ItemUsesExtendedStyleOption);
    setZValue(1e6 - 1);  // above every curve, under the handles
    setVisible(false);
}

QColor JointMarksItem::colorOf(engine::Joint::Level level)
{
    switch (level) {
    case engine::Joint::Level::G2: return {40, 170, 70};
    case engine::Joint::Level::G1: return {235, 180, 0};
    case engine::Joint::Level::G0:
    case engine::Joint::Level::None: return {215, 40, 40};
    }
    return Qt::black;
}

void JointMarksItem::setCurve(model::CurveId id)
{
    m_curve = id;
    refresh();
}

void JointMarksItem::setShown(bool shown)
{
    m_shown = shown;
    setVisible(shown);
    refresh();
}

void JointMarksItem::setPixelSize(double sceneUnitsPerPixel)
{
    if (sceneUnitsPerPixel == m_pixel)
        return;
    m_pixel = sceneUnitsPerPixel;
    updateBounds();
}

void JointMarksItem::refresh()
{
    m_marks.clear();
    const model::CurveData* c = m_document.curve(m_curve);
    const engine::PiecewiseCurve* curve = m_shown && c && c->visible ? m_document.solved(m_curve) : nullptr;
    if (curve)
        for (const engine::Joint& j : engine::joints(*curve))
            m_marks.push_back({m_view->toScene(curve->point(j.after, 0.0)), j.level});
    updateBounds();
    update();
}

void JointMarksItem::updateBounds()
{
    // by hand: QRectF::united skips empty rectangles, and a point's is empty
    QRectF r;
    if (!m_marks.empty()) {
        QPointF low = m_marks.front().at, high = low;
        for (const Mark& m : m_marks) {
            low = QPointF(std::min(low.x(), m.at.x()), std::min(low.y(), m.at.y()));
            high = QPointF(std::max(high.x(), m.at.x()), std::max(high.y(), m.at.y()));
        }
        const double pad = 2 * markPixels * m_pixel;
        r = QRectF(low, high).adjusted(-pad, -pad, pad, pad);
    }
    if (r != m_bounds) {
        prepareGeometryChange();
        m_bounds = r;
    }
}

QRectF JointMarksItem::boundingRect() const
{
    return m_bounds;
}

void JointMarksItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const double r = markPixels * m_pixel;
    const QRectF exposed = option->exposedRect.adjusted(-r, -r, r, r);
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setBrush(Qt::NoBrush);
    for (const Mark& m : m_marks)
        if (exposed.contains(m.at)) {
            QPen ring(colorOf(m.level), 2.5);  // a ring around the point marker, which sits on the joint
            ring.setCosmetic(true);
            painter->setPen(ring);
            painter->drawEllipse(m.at, r, r);
        }
}

}  // namespace curves::view
