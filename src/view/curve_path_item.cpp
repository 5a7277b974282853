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
constexpr double detailPixels = 4.0;      // segments shorter than this on screen are drawn flattened
constexpr double flatnessPixels = 0.2;    // the flattening's tolerance

// Appends z's polyline after its first point: halved until both controls lie within `tol` of the
// chord (the engine's criterion: the curve lies within tol of the polyline).
void appendFlattened(const engine::CubicBezier& z, double tol, int depth, QPolygonF& out)
{
    const engine::Vec3 chord = z.p3 - z.p0;
    const double length2 = chord.squaredNorm();
    auto off = [&](const engine::Vec3& c) {
        if (length2 == 0.0)
            return (c - z.p0).norm();
        const double s = std::clamp((c - z.p0).dot(chord) / length2, 0.0, 1.0);
        return (c - (z.p0 + s * chord)).norm();
    };
    if (depth >= 10 || (off(z.c1) <= tol && off(z.c2) <= tol)) {
        out.append(toScene(z.p3));
        return;
    }
    const auto [left, right] = z.split(0.5);
    appendFlattened(left, tol, depth + 1, out);
    appendFlattened(right, tol, depth + 1, out);
}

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
                       m_solved != bool(curve) || m_showComb || m_showPolygon;
    m_solved = curve != nullptr;
    if (whole) {
        m_chunks.assign(chunks, {});
        for (std::size_t c = 0; c < chunks; ++c)
            rebuildChunk(c);
        refreshControlPolygon();
        if (m_showComb)
            rebuildComb();
        updateBounds(true);
        return;
    }
    // a local edit: rebuild and repaint only the chunks of the changed segments (wrapping on
    // closed curves), where they were and where they are now
    QRectF dirty;
    for (int k = 0; k < count; ++k) {
        const std::size_t s = std::size_t(firstSegment + k) % segments;
        if (k == 0 || s % segmentsPerChunk == 0) {
            const std::size_t c = s / segmentsPerChunk;
            dirty = dirty.united(m_chunks[c].bounds);
            rebuildChunk(c);
            dirty = dirty.united(m_chunks[c].bounds);
        }
    }
    updateBounds(false);
    const double pad = strokePadding();
    update(dirty.adjusted(-pad, -pad, pad, pad));
}

void CurvePathItem::rebuildChunk(std::size_t chunk)
{
    const engine::PiecewiseCurve& curve = *m_document.solved(m_id);
    const int first = int(chunk) * segmentsPerChunk;
    const int last = std::min(curve.segmentCount(), first + segmentsPerChunk);
    Chunk& c = m_chunks[chunk];
    c = {};
    c.segments = last - first;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300;  // the control points' box
    for (int s = first; s < last; ++s)
        for (const engine::CubicBezier& z : curve.segmentPieces(s))
            for (const engine::Vec3* p : {&z.p0, &z.c1, &z.c2, &z.p3}) {
                x0 = std::min(x0, p->x());
                x1 = std::max(x1, p->x());
                y0 = std::min(y0, -p->y());
                y1 = std::max(y1, -p->y());
            }
    c.bounds = QRectF(QPointF(x0, y0), QPointF(x1, y1));
    updateDetail(c, first);
    if (c.detail.isEmpty())
        buildPath(c, first);  // drawn flattened, a chunk needs no path until the zoom changes
}

void CurvePathItem::buildPath(Chunk& chunk, int firstSegment) const
{
    const engine::PiecewiseCurve& curve = *m_document.solved(m_id);
    QPainterPath path;
    for (int s = firstSegment; s < firstSegment + chunk.segments; ++s)
        for (const engine::CubicBezier& z : curve.segmentPieces(s)) {
            if (path.isEmpty())
                path.moveTo(toScene(z.p0));
            path.cubicTo(toScene(z.c1), toScene(z.c2), toScene(z.p3));
        }
    chunk.path = path;
}

void CurvePathItem::updateDetail(Chunk& chunk, int firstSegment) const
{
    chunk.detail.clear();
    const engine::PiecewiseCurve* curve = m_document.solved(m_id);
    const double extent = std::hypot(chunk.bounds.width(), chunk.bounds.height()) / m_pixel;  // in pixels
    if (!curve || chunk.segments == 0 || extent / chunk.segments > detailPixels)
        return;
    chunk.detail.reserve(chunk.segments * 2 + 1);
    const double tol = flatnessPixels * m_pixel;
    for (int s = firstSegment; s < firstSegment + chunk.segments; ++s)
        for (const engine::CubicBezier& z : curve->segmentPieces(s)) {
            if (chunk.detail.isEmpty())
                chunk.detail.append(toScene(z.p0));
            appendFlattened(z, tol, 0, chunk.detail);
        }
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

double CurvePathItem::strokePadding() const
{
    const model::CurveData* data = m_document.curve(m_id);
    // the stroke is at least two pixels wide on screen, whatever its width in the document
    return std::max(data ? data->style.width : 0.0, 3.0 * m_pixel);
}

void CurvePathItem::updateBounds(bool repaint)
{
    QRectF r;
    for (const Chunk& c : m_chunks)
        r = r.united(c.bounds);
    r = r.united(m_polygon.controlPointRect()).united(m_comb.controlPointRect());
    const double pad = strokePadding();
    const QRectF needed = r.adjusted(-pad, -pad, pad, pad);
    // a local edit that stays inside keeps the bounds, so only its region is repainted;
    // growing bounds grow with room to spare, so a drag outwards does not repaint every step
    if (repaint || !m_bounds.contains(needed)) {
        const double grow = repaint ? 0.0 : 0.1 * std::max(needed.width(), needed.height());
        prepareGeometryChange();
        m_bounds = needed.adjusted(-grow, -grow, grow, grow);
        update();
    }
}

void CurvePathItem::setPixelSize(double sceneUnitsPerPixel)
{
    if (sceneUnitsPerPixel == m_pixel)
        return;
    m_pixel = sceneUnitsPerPixel;
    for (std::size_t c = 0; c < m_chunks.size(); ++c) {
        Chunk& chunk = m_chunks[c];
        updateDetail(chunk, int(c) * segmentsPerChunk);
        if (chunk.detail.isEmpty() && chunk.path.isEmpty() && chunk.segments > 0)
            buildPath(chunk, int(c) * segmentsPerChunk);
    }
    updateBounds(false);
}

void CurvePathItem::setShowControlPolygon(bool show)
{
    if (show == m_showPolygon)
        return;
    m_showPolygon = show;
    refreshControlPolygon();
    updateBounds(true);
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
    updateBounds(true);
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
        QPen pen(QColor(0xd6, 0x27, 0x28), 1.5, Qt::DashLine);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawPath(m_polygon);
        return;
    }
    if (m_showPolygon) {
        QPen pen(QColor(120, 120, 120), 1.0, Qt::DotLine);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawPath(m_polygon);
    }
    if (m_showComb) {
        QColor comb = data->style.color;
        comb.setAlpha(110);
        QPen pen(comb, 1.0);
        pen.setCosmetic(true);
        painter->setPen(pen);
        painter->drawPath(m_comb);
    }
    // the stroke never gets thinner than a pixel and a half, so hairlines stay visible; a stroke
    // a few pixels wide is drawn with a cosmetic pen: the same pixels, many times faster
    const double minimum = (m_current ? 2.0 : 1.5) * pixel;
    QPen pen(data->style.color, std::max(data->style.width, minimum));
    if (pen.widthF() <= 3.0 * pixel) {
        pen.setWidthF(pen.widthF() / pixel);
        pen.setCosmetic(true);
    }
    pen.setCapStyle(Qt::RoundCap);
    pen.setJoinStyle(Qt::RoundJoin);
    // where segments are smaller than pixels the curve is drawn one pixel wide: Qt's fastest stroke
    QPen detailPen(data->style.color, pen.isCosmetic() ? 1.0 : pen.widthF());
    detailPen.setCosmetic(pen.isCosmetic());
    detailPen.setJoinStyle(Qt::BevelJoin);
    detailPen.setCapStyle(Qt::FlatCap);
    painter->setBrush(Qt::NoBrush);
    const double reach = strokePadding();
    for (const Chunk& c : m_chunks) {
        if (!exposed.intersects(inflated(c.bounds, reach)))
            continue;
        if (c.detail.isEmpty()) {
            painter->setPen(pen);
            painter->drawPath(c.path);
        } else {
            painter->setPen(detailPen);  // vertices closer than pixels: joins are invisible, and costly
            painter->drawPolyline(c.detail);
        }
    }
}

}  // namespace curves::view
