#include "view/curve_path_item.h"

#include "view/curve_groups.h"
#include "view/drag_backdrop.h"

#include <QGraphicsScene>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <cmath>
#include <set>

namespace curves::view {

namespace {

constexpr double detailPixels = 4.0;    // segments shorter than this on screen are drawn flattened
constexpr double flatnessPixels = 0.2;  // the flattening's tolerance

QRectF inflated(const QRectF& r, double by)
{
    return r.adjusted(-by, -by, by, by);
}

}  // namespace

QRectF CurvePathItem::Chunk::extent() const
{
    return bounds.united(combPath.controlPointRect());
}

CurvePathItem::CurvePathItem(const model::Document& document, model::CurveId id, const Projection& view)
    : m_document(document), m_id(id), m_view(&view)
{
    setFlag(ItemUsesExtendedStyleOption);
    refresh();
}

void CurvePathItem::setLayer(CurveLayer* layer)
{
    if (drawnByLayer())
        repaint();  // where the old layer drew it
    m_layer = layer;
    choosePainter();
    if (CurveLayer* drawer = this->layer()) {
        drawer->hold(m_bounds);
        repaint();
    }
}

void CurvePathItem::choosePainter()
{
    QGraphicsItem* parent = m_layer && cacheMode() != NoCache ? m_layer : nullptr;
    if (parentItem() == parent)
        return;
    if (!parent && scene())
        scene()->removeItem(this);  // Qt repaints where it painted it
    else
        setParentItem(parent);  // enters the layer's scene, where Qt paints it
}

CurveLayer* CurvePathItem::layer() const
{
    return drawnByLayer() ? m_layer : nullptr;
}

void CurvePathItem::repaint(const QRectF& area)
{
    CurveLayer* drawer = layer();
    if (!drawer) {
        update(area);
        return;
    }
    if (const QRectF r = area.isNull() ? m_bounds : area; !r.isEmpty()) {
        drawer->update(r);
        DragBackdrop::repainted(*this, drawer->scene(), r);  // unless this curve is the dragged one, the pictures of it are stale
    }
}

QVariant CurvePathItem::itemChange(GraphicsItemChange change, const QVariant& value)
{
    switch (change) {
    case ItemZValueHasChanged:
        if (m_layer)
            m_layer->restacked();
        [[fallthrough]];
    case ItemVisibleHasChanged:  // Qt repaints what it paints itself; a layer's curve is repainted here
        if (drawnByLayer())
            repaint();
        break;
    default:
        break;
    }
    return QGraphicsItem::itemChange(change, value);
}

const engine::PiecewiseCurve* CurvePathItem::curve() const
{
    return m_document.solved(m_id);
}

void CurvePathItem::refresh()
{
    if (drawnByLayer())
        repaint();  // where it was, whoever draws it next
    const engine::PiecewiseCurve* c = curve();
    const std::size_t segments = c ? std::size_t(c->segmentCount()) : 0;
    m_solved = c != nullptr;
    m_segmentsPerChunk = segments >= cachedSegments ? denseSegmentsPerChunk : fewSegmentsPerChunk;
    m_chunks.assign((segments + std::size_t(m_segmentsPerChunk) - 1) / std::size_t(m_segmentsPerChunk), {});
    // a dense curve is painted once into a pixmap of what the view shows, and repainted there
    // only where it changes: a repaint of the window is then a copy (48 ms to 1 ms at 1e6 points)
    setCacheMode(segments >= cachedSegments ? DeviceCoordinateCache : NoCache);
    choosePainter();
    for (std::size_t k = 0; k < m_chunks.size(); ++k)
        buildChunk(k);
    rebuildPolygon();
    updateCombMax();
    changed({}, true);
}

void CurvePathItem::refreshSegments(int firstSegment, int count)
{
    const engine::PiecewiseCurve* c = curve();
    const int segments = c ? c->segmentCount() : 0;
    const std::size_t chunks = std::size_t((segments + m_segmentsPerChunk - 1) / m_segmentsPerChunk);
    const int wanted = segments >= cachedSegments ? denseSegmentsPerChunk : fewSegmentsPerChunk;
    if (!c || !m_solved || chunks != m_chunks.size() || wanted != m_segmentsPerChunk || count >= segments || count <= 0) {
        refresh();
        return;
    }
    // the chunks of the changed segments, and of the segment after them (its comb envelope
    // starts at their end), wrapping on closed curves
    std::set<std::size_t> touched;
    for (int k = 0; k <= count; ++k) {
        const int s = firstSegment + k;
        if (s >= segments && !c->closed())
            break;
        touched.insert(std::size_t((s % segments) / m_segmentsPerChunk));
    }
    QRectF dirty;
    for (std::size_t k : touched) {
        dirty = dirty.united(m_chunks[k].extent());
        buildChunk(k);
        dirty = dirty.united(m_chunks[k].extent());
    }
    updateCombMax();
    changed(dirty, false);
}

void CurvePathItem::refreshPoints(int first, int last)
{
    if (m_solved && !m_showPolygon)
        return;
    const model::CurveData* data = m_document.curve(m_id);
    const int n = data ? int(data->spec.points.size()) : 0;
    const std::size_t chunks = n > 1 ? std::size_t((n - 2) / pointsPerChunk + 1) : 0;
    if (chunks != m_polygon.size()) {
        rebuildPolygon();
        changed({}, true);
        return;
    }
    std::set<std::size_t> touched;
    for (int i = std::max(first - 1, 0); i <= std::min(last, n - 2); ++i)  // the lines from i to i + 1
        touched.insert(std::size_t(i / pointsPerChunk));
    if (data->spec.closed && chunks > 0 && (first == 0 || last >= n - 1))
        touched.insert(chunks - 1);  // the closing line
    QRectF dirty;
    for (std::size_t k : touched) {
        dirty = dirty.united(m_polygon[k].bounds);
        buildPolygonChunk(k);
        dirty = dirty.united(m_polygon[k].bounds);
    }
    changed(dirty, false);
}

void CurvePathItem::refreshStyle()
{
    changed({}, true);  // the width changes the padding, the colour every pixel
}

void CurvePathItem::buildChunk(std::size_t chunk)
{
    ++m_chunkBuilds;
    const engine::PiecewiseCurve& c = *curve();
    const int first = int(chunk) * m_segmentsPerChunk;
    const int last = std::min(c.segmentCount(), first + m_segmentsPerChunk);
    Chunk& k = m_chunks[chunk];
    k = {};
    k.segments = last - first;
    const std::span<const engine::CubicBezier> all(c.bezier());
    const std::span<const engine::CubicBezier> first0 = c.segmentPieces(first), last1 = c.segmentPieces(last - 1);
    k.bounds = m_view->sceneRect(engine::controlBox(all.subspan(std::size_t(first0.data() - all.data()),
                                                         std::size_t(last1.data() + last1.size() - first0.data()))));
    if (m_showComb)
        sampleCombOf(k, first);
}

void CurvePathItem::buildPath(Chunk& chunk, int firstSegment) const
{
    const engine::PiecewiseCurve& c = *curve();
    QPainterPath path;
    for (int s = firstSegment; s < firstSegment + chunk.segments; ++s)
        for (const engine::CubicBezier& z : c.segmentPieces(s)) {
            if (path.isEmpty())
                path.moveTo(m_view->toScene(z.p0));
            path.cubicTo(m_view->toScene(z.c1), m_view->toScene(z.c2), m_view->toScene(z.p3));
        }
    chunk.path = path;
}

void CurvePathItem::prepareToDraw(Chunk& chunk, int firstSegment) const
{
    if (chunk.detailPixel == m_pixel)
        return;
    updateDetail(chunk, firstSegment);
    if (chunk.detail.isEmpty() && chunk.path.isEmpty())
        buildPath(chunk, firstSegment);  // drawn flattened, a chunk needs no path until the zoom changes
    chunk.detailPixel = m_pixel;
}

void CurvePathItem::updateDetail(Chunk& chunk, int firstSegment) const
{
    chunk.detail.clear();
    const engine::PiecewiseCurve* c = curve();
    const double extent = std::hypot(chunk.bounds.width(), chunk.bounds.height()) / m_pixel;  // in pixels
    if (!c || chunk.segments == 0 || extent / chunk.segments > detailPixels)
        return;
    chunk.detail.reserve(chunk.segments * 2 + 1);
    const double tol = flatnessPixels * m_pixel;
    auto append = [this, &chunk](const engine::Vec3& p) { chunk.detail.append(m_view->toScene(p)); };
    for (int s = firstSegment; s < firstSegment + chunk.segments; ++s)
        for (const engine::CubicBezier& z : c->segmentPieces(s)) {
            if (chunk.detail.isEmpty())
                append(z.p0);
            engine::flattenPiece(z, tol, append);
        }
}

void CurvePathItem::sampleCombOf(Chunk& chunk, int firstSegment) const
{
    chunk.comb = sampleComb(*curve(), firstSegment, chunk.segments, m_pixel, *m_view);
    chunk.combPath = combPath(chunk.comb, m_combScale);
}

void CurvePathItem::buildPolygonChunk(std::size_t chunk)
{
    const model::CurveData* data = m_document.curve(m_id);
    const auto& points = data->spec.points;
    const std::size_t first = chunk * pointsPerChunk;
    const std::size_t last = std::min(points.size() - 1, first + pointsPerChunk);
    QPainterPath path;
    path.moveTo(m_view->toScene(points[first]));
    for (std::size_t i = first + 1; i <= last; ++i)
        path.lineTo(m_view->toScene(points[i]));
    if (data->spec.closed && last == points.size() - 1 && points.size() > 2)
        path.lineTo(m_view->toScene(points.front()));
    m_polygon[chunk] = {path, path.controlPointRect()};
}

void CurvePathItem::rebuildPolygon()
{
    m_polygon.clear();
    const model::CurveData* data = m_document.curve(m_id);
    const int n = data ? int(data->spec.points.size()) : 0;
    if (n < 2 || (m_solved && !m_showPolygon))
        return;
    m_polygon.resize(std::size_t((n - 2) / pointsPerChunk + 1));
    for (std::size_t k = 0; k < m_polygon.size(); ++k)
        buildPolygonChunk(k);
}

void CurvePathItem::updateCombMax()
{
    m_combMax = 0.0;
    if (m_showComb)
        for (const Chunk& c : m_chunks)
            m_combMax = std::max(m_combMax, c.comb.maxCurvature);
}

double CurvePathItem::strokePadding() const
{
    const model::CurveData* data = m_document.curve(m_id);
    // room for the stroke (at least two pixels on screen) and the selection halo (seven)
    return std::max(data ? data->style.width : 0.0, 4.0 * m_pixel);
}

void CurvePathItem::changed(const QRectF& dirty, bool whole)
{
    QRectF r;
    for (const Chunk& c : m_chunks)
        r = r.united(c.extent());
    for (const PolygonChunk& p : m_polygon)
        r = r.united(p.bounds);
    const double pad = strokePadding();
    const QRectF needed = inflated(r, pad);
    // a local edit that stays inside keeps the bounds, so only its region is repainted;
    // growing bounds grow with room to spare, so a drag outwards does not repaint every step
    if (whole || !m_bounds.contains(needed)) {
        const double grow = whole ? 0.0 : 0.1 * std::max(needed.width(), needed.height());
        const QRectF old = m_bounds;
        prepareGeometryChange();
        m_bounds = inflated(needed, grow);
        if (CurveLayer* drawer = layer()) {
            drawer->hold(m_bounds);
            repaint(old.united(m_bounds));  // Qt repaints where an item it paints was; a layer's curve says so
        } else {
            update();
        }
        return;
    }
    if (!dirty.isNull())
        repaint(inflated(dirty, pad));
}

void CurvePathItem::setPixelSize(double sceneUnitsPerPixel)
{
    if (sceneUnitsPerPixel == m_pixel)
        return;
    m_pixel = sceneUnitsPerPixel;  // each chunk's detail follows when it is next painted
    if (m_showComb) {
        for (std::size_t k = 0; k < m_chunks.size(); ++k)
            sampleCombOf(m_chunks[k], int(k) * m_segmentsPerChunk);  // needles a few pixels apart at every zoom
        updateCombMax();
    }
    changed({}, false);
}

void CurvePathItem::setShowControlPolygon(bool show)
{
    if (show == m_showPolygon)
        return;
    m_showPolygon = show;
    rebuildPolygon();
    changed({}, true);
}

void CurvePathItem::setShowComb(bool show)
{
    if (show == m_showComb)
        return;
    m_showComb = show;
    for (std::size_t k = 0; k < m_chunks.size(); ++k) {
        if (show) {
            sampleCombOf(m_chunks[k], int(k) * m_segmentsPerChunk);
        } else {
            m_chunks[k].comb = {};
            m_chunks[k].combPath = QPainterPath();
        }
    }
    updateCombMax();
    changed({}, true);
}

void CurvePathItem::setCombScale(double scale)
{
    if (scale == m_combScale || !(scale > 0.0) || !std::isfinite(scale))
        return;
    m_combScale = scale;
    if (!m_showComb)
        return;
    for (Chunk& c : m_chunks)
        c.combPath = combPath(c.comb, scale);
    changed({}, true);
}

void CurvePathItem::setCurrent(bool current)
{
    if (current == m_current)
        return;
    m_current = current;
    repaint();
}

void CurvePathItem::setHighlighted(bool on)
{
    if (on == m_highlighted)
        return;
    m_highlighted = on;
    repaint();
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
    const double reach = strokePadding();
    painter->setRenderHint(QPainter::Antialiasing);
    painter->setBrush(Qt::NoBrush);
    auto drawPolygon = [&](const QPen& pen) {
        painter->setPen(pen);
        for (const PolygonChunk& p : m_polygon)
            if (exposed.intersects(inflated(p.bounds, reach)))
                painter->drawPath(p.path);
    };
    // Thin lines are solid one-pixel cosmetic lines, the fastest Qt draws (a wider or a
    // non-cosmetic pen goes through Qt's general stroker, forty times slower on a dense polyline).
    // No dashes: Qt restarts a dash pattern where a partial repaint clips the line.
    auto thin = [](const QColor& color) {
        QPen pen(color, 1.0);
        pen.setCosmetic(true);
        return pen;
    };
    if (!m_solved) {
        drawPolygon(thin(QColor(0xd6, 0x27, 0x28, 200)));
        return;
    }
    if (m_showPolygon)
        drawPolygon(thin(QColor(150, 150, 160)));
    if (m_showComb) {
        QColor comb = data->style.color;
        comb.setAlpha(110);
        painter->setPen(thin(comb));
        for (const Chunk& c : m_chunks)
            if (exposed.intersects(inflated(c.combPath.controlPointRect(), reach)))
                painter->drawPath(c.combPath);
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
    // where segments are smaller than pixels a stroke of up to two pixels is drawn one pixel
    // wide, Qt's fastest; a wider one keeps its width, or the curve would change width from one
    // chunk to the next
    const double detailWidth = pen.isCosmetic() && pen.widthF() <= 2.0 ? 1.0 : pen.widthF();
    QPen detailPen(data->style.color, detailWidth);
    detailPen.setCosmetic(pen.isCosmetic());
    detailPen.setJoinStyle(Qt::BevelJoin);
    detailPen.setCapStyle(Qt::FlatCap);
    if (m_highlighted) {
        QPen halo(QColor(0, 120, 215, 90), 7.0);
        halo.setCosmetic(true);
        halo.setCapStyle(Qt::RoundCap);
        halo.setJoinStyle(Qt::RoundJoin);
        painter->setPen(halo);
        for (std::size_t k = 0; k < m_chunks.size(); ++k) {
            Chunk& c = m_chunks[k];
            if (!exposed.intersects(inflated(c.bounds, reach)))
                continue;
            prepareToDraw(c, int(k) * m_segmentsPerChunk);
            c.detail.isEmpty() ? painter->drawPath(c.path) : painter->drawPolyline(c.detail);
        }
    }
    for (std::size_t k = 0; k < m_chunks.size(); ++k) {
        Chunk& c = m_chunks[k];
        if (!exposed.intersects(inflated(c.bounds, reach)))
            continue;
        prepareToDraw(c, int(k) * m_segmentsPerChunk);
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
