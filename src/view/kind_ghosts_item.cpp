#include "view/kind_ghosts_item.h"

#include "engine/kind_comparison.h"
#include "engine/piecewise_curve.h"

#include <QPainter>

#include <variant>

namespace curves::view {

namespace {

QColor ghostColor(engine::CurveKind kind)
{
    switch (kind) {
    case engine::CurveKind::Natural: return {148, 103, 189};
    case engine::CurveKind::CatmullRom: return {255, 127, 14};
    case engine::CurveKind::Cardinal: return {23, 160, 180};
    case engine::CurveKind::Hobby: return {44, 160, 44};
    default: return {200, 40, 40};
    }
}

}  // namespace

KindGhostsItem::KindGhostsItem(const model::Document& document, const Projection& view) : m_document(document), m_view(&view)
{
    setZValue(-1);  // under every curve: they are the ones being judged
    setVisible(false);
}

void KindGhostsItem::setCurve(model::CurveId id)
{
    m_curve = id;
    refresh();
}

void KindGhostsItem::setShown(bool shown)
{
    m_shown = shown;
    setVisible(shown);
    refresh();
}

void KindGhostsItem::setPixelSize(double sceneUnitsPerPixel)
{
    m_pixel = sceneUnitsPerPixel;
    prepareGeometryChange();  // the labels' room is in pixels
}

void KindGhostsItem::refresh()
{
    m_ghosts.clear();
    const model::CurveData* c = m_document.curve(m_curve);
    if (m_shown && c && c->visible && c->spec.points.size() <= maxGhostPoints)
        for (const engine::KindGhost& g : engine::comparedKinds(c->spec)) {
            const auto curve = std::get<engine::PiecewiseCurve>(engine::PiecewiseCurve::build(g.spec));
            if (curve.segmentCount() == 0)
                continue;
            Ghost ghost{g.kind, QString::fromStdString(g.label), {}, {}, ghostColor(g.kind)};
            // the projection is linear: projected control points are the projected curve's
            for (const engine::CubicBezier& z : curve.bezier()) {
                if (ghost.path.isEmpty())
                    ghost.path.moveTo(m_view->toScene(z.p0));
                ghost.path.cubicTo(m_view->toScene(z.c1), m_view->toScene(z.c2), m_view->toScene(z.p3));
            }
            // labels spread along the curve, one ghost after another
            const int segments = curve.segmentCount();
            const double along = (1.0 + double(m_ghosts.size())) / 5.0 * segments;
            const int segment = std::min(segments - 1, int(along));
            ghost.labelAt = m_view->toScene(curve.point(segment, along - segment));
            m_ghosts.push_back(std::move(ghost));
        }
    QRectF r;
    for (const Ghost& g : m_ghosts)
        r = r.isNull() ? g.path.controlPointRect() : r.united(g.path.controlPointRect());
    prepareGeometryChange();
    m_bounds = r;
    update();
}

QRectF KindGhostsItem::boundingRect() const
{
    const double pad = 160.0 * m_pixel;  // a label's width beside its point
    return m_bounds.isNull() ? QRectF() : m_bounds.adjusted(-pad, -pad, pad, pad);
}

void KindGhostsItem::paint(QPainter* painter, const QStyleOptionGraphicsItem*, QWidget*)
{
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setBrush(Qt::NoBrush);
    for (const Ghost& g : m_ghosts) {
        QColor faint = g.color;
        faint.setAlpha(170);
        QPen pen(faint, 1.5, Qt::DashLine);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawPath(g.path);
    }
    // the labels in pixels, upright whatever the view's transform
    const QTransform toDevice = painter->worldTransform();
    painter->save();
    painter->resetTransform();
    for (const Ghost& g : m_ghosts) {
        const QPointF at = toDevice.map(g.labelAt) + QPointF(6, -6);
        painter->setPen(g.color.darker(130));
        painter->drawText(at, g.label);
    }
    painter->restore();
}

}  // namespace curves::view
