#include "view/curve_path_item.h"

#include "engine/analysis.h"
#include "view/scene_coordinates.h"

#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>

namespace curves::view {

namespace {

constexpr int maxCombNeedles = 20000;

QRectF inflated(const QRectF& r, double by)
{
    return r.adjusted(-by, -by, by, by);
}

}  // namespace

CurvePathItem::CurvePathItem(const model::Document& document, model::CurveId id) : m_document(document), m_id(id)
{
    setFlag(ItemUsesExtendedStyleOption);
    refresh();
}

void CurvePathItem::refresh(int firstSegment, int count)
{
    const engine::PiecewiseCurve* curve = m_document.solved(m_id);
    const std::size_t segments = curve ? std::size_t(curve->segmentCount()) : 0;
    const std::size_t chunks = (segments + segmentsPerChunk - 1) / segmentsPerChunk;
    const bool whole = count < 0 || !curve || chunks != m_chunks.size() || std::size_t(count) >= segments ||
                       m_solved != bool(curve);
    m_solved = curve != nullptr;
    if (whole) {
        m_chunks.assign(chunks, {});
        for (std::size_t c = 0; c < chunks; ++c)
            rebuildChunk(c);
    } else {
        // the changed segments, wrapping on closed curves, mapped to their chunks
        for (int k = 0; k < count; ++k) {
            const std::size_t s = std::size_t(firstSegment + k) % segments;
            if (k == 0 || s % segmentsPerChunk == 0)
                rebuildChunk(s / segmentsPerChunk);
        }
    }
    refreshControlPolygon();
    if (m_showComb)
        rebuildComb();
    updateBounds();
}

void CurvePathItem::rebuildChunk(std::size_t chunk)
{
    const engine::PiecewiseCurve& curve = *m_document.solved(m_id);
    const int first = int(chunk) * segmentsPerChunk;
    const int last = std::min(curve.segmentCount(), first + segmentsPerChunk);
    QPainterPath path;
    for (int s = first; s < last; ++s)
        for (const engine::CubicBezier& z : curve.segmentPieces(s)) {
            if (path.isEmpty())
                path.moveTo(toScene(z.p0));
            path.cubicTo(toScene(z.c1), toScene(z.c2), toScene(z.p3));
        }
    m_chunks[chunk] = {path, path.controlPointRect()};
}

void CurvePathItem::refreshControlPolygon()
{
    const model::CurveData* data = m_document.curve(m_id);
    m_polygon = QPainterPath();
    if (!data || data->spec.points.empty())
        return;
    if (!m_solved || m_showPolygon) {
        const auto& points = data->spec.points;
        m_polygon.moveTo(toScene(points.front()));
        for (std::size_t i = 1; i < points.size(); ++i)
            m_polygon.lineTo(toScene(points[i]));
        if (data->spec.closed && points.size() > 2)
            m_polygon.closeSubpath();
    }
}

void CurvePathItem::rebuildComb()
{
    m_comb = QPainterPath();
    const engine::PiecewiseCurve* curve = m_document.solved(m_id);
    if (!curve || curve->segmentCount() == 0)
        return;
    const int perSegment = std::clamp(maxCombNeedles / curve->segmentCount(), 2, 16);
    struct Needle {
        QPointF base;
        QPointF normal;
        double k;
    };
    std::vector<Needle> needles;
    double maxK = 0.0;
    for (int s = 0; s < curve->segmentCount(); ++s)
        for (int j = 0; j < perSegment; ++j) {
            const double t = double(j) / double(perSegment);
            const engine::Vec3 d = curve->derivative(s, t);
            const double speed = std::hypot(d.x(), d.y());
            if (!(speed > 0.0))
                continue;
            const double k = engine::curvature(*curve, s, t);
            // scene y is down: the left normal (-dy, dx) in document space is (-dy, -dx) flipped
            needles.push_back({toScene(curve->point(s, t)), QPointF(-d.y() / speed, -d.x() / speed), k});
            maxK = std::max(maxK, std::abs(k));
        }
    if (needles.empty() || !(maxK > 0.0))
        return;
    const QRectF box = m_chunks.empty() ? QRectF() : m_bounds;
    const double longest = 0.15 * std::max(std::hypot(box.width(), box.height()), 1e-9);
    const double scale = longest / maxK;  // the sharpest bend gets the longest needle
    QPainterPath envelope;
    for (const Needle& n : needles) {
        const QPointF tip = n.base - n.normal * (n.k * scale);  // needles point away from the centre of curvature
        m_comb.moveTo(n.base);
        m_comb.lineTo(tip);
        if (envelope.isEmpty())
            envelope.moveTo(tip);
        else
            envelope.lineTo(tip);
    }
    m_comb.addPath(envelope);
}

void CurvePathItem::updateBounds()
{
    QRectF r;
    for (const Chunk& c : m_chunks)
        r = r.united(c.bounds);
    r = r.united(m_polygon.controlPointRect()).united(m_comb.controlPointRect());
    const model::CurveData* data = m_document.curve(m_id);
    const double pad = (data ? data->style.width : 0.0) + 1e-6 * std::max(r.width(), r.height()) + 1e-9;
    const QRectF padded = inflated(r, pad);
    if (padded != m_bounds) {
        prepareGeometryChange();
        m_bounds = padded;
    }
    update();
}

void CurvePathItem::setShowControlPolygon(bool show)
{
    if (show == m_showPolygon)
        return;
    m_showPolygon = show;
    refreshControlPolygon();
    updateBounds();
}

void CurvePathItem::setShowComb(bool show)
{
    if (show == m_showComb)
        return;
    m_showComb = show;
    if (show)
        rebuildComb();
    else
        m_comb = QPainterPath();
    updateBounds();
}

void CurvePathItem::setCurrent(bool current)
{
    if (current == m_current)
        return;
    m_current = current;
    update();
}

QRectF CurvePathItem::boundingRect() const
{
    return m_bounds;
}

void CurvePathItem::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget*)
{
    const model::CurveData* data = m_document.curve(m_id);
    if (!data)
        return;
    const QRectF exposed = option->exposedRect;
    const double pixel = 1.0 / std::max(painter->worldTransform().m11(), 1e-12);  // scene units per pixel
    painter->setRenderHint(QPainter::Antialiasing);
    if (!m_solved) {
        QPen pen(QColor(0xd6, 0x27, 0x28), 1.5 * pixel, Qt::DashLine);
        painter->setPen(pen);
        painter->drawPath(m_polygon);
        return;
    }
    if (m_showPolygon) {
        painter->setPen(QPen(QColor(120, 120, 120), pixel, Qt::DotLine));
        painter->drawPath(m_polygon);
    }
    if (m_showComb) {
        QColor comb = data->style.color;
        comb.setAlpha(110);
        painter->setPen(QPen(comb, pixel));
        painter->drawPath(m_comb);
    }
    // the stroke never gets thinner than a pixel and a half, so hairlines stay visible
    QPen pen(data->style.color, std::max(data->style.width, (m_current ? 2.0 : 1.5) * pixel));
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    painter->setPen(pen);
    painter->setBrush(Qt::NoBrush);
    for (const Chunk& c : m_chunks)
        if (exposed.intersects(inflated(c.bounds, pen.widthF())))
            painter->drawPath(c.path);
}

}  // namespace curves::view
