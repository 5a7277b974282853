#include "view/drag_backdrop.h"

#include <QGraphicsItem>
#include <QGraphicsScene>
#include <QGraphicsView>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

#include <cmath>
#include <limits>

namespace curves::view {

namespace {

int liftedViews = 0;  // views with a lifted curve anywhere: a curve's repaint asks nothing when none

// The rectangle in an image's pixels of a rectangle in its logical (device-independent) pixels.
QRectF inImagePixels(const QRect& logical, double ratio)
{
    return {logical.x() * ratio, logical.y() * ratio, logical.width() * ratio, logical.height() * ratio};
}

}  // namespace

template <typename Visit>
void DragBackdrop::forEachTile(const QRect& device, Visit visit)
{
    for (int row = device.top() / tilePixels; row <= device.bottom() / tilePixels; ++row)
        for (int column = device.left() / tilePixels; column <= device.right() / tilePixels; ++column)
            visit(column, row);
}

DragBackdrop::DragBackdrop(QGraphicsView& view, BackgroundPainter background, CurvesPainter curves)
    : QObject(view.viewport()), m_view(view), m_background(std::move(background)), m_curves(std::move(curves))
{
}

DragBackdrop::~DragBackdrop()
{
    if (m_lifted)
        --liftedViews;
}

DragBackdrop* DragBackdrop::of(const QWidget* viewport)
{
    return viewport ? viewport->findChild<DragBackdrop*>(QString(), Qt::FindDirectChildrenOnly) : nullptr;
}

void DragBackdrop::lift(QGraphicsItem* item)
{
    if (item == m_lifted)
        return;
    liftedViews += (item ? 1 : 0) - (m_lifted ? 1 : 0);
    m_lifted = item;
    m_inUse = false;
    // the view paints again, as it paints, what the drag showed from the tiles: a tile can differ
    // from the window's own paint in a few antialiased pixels (Qt rasterises a stroke a little
    // otherwise on an image of the viewport than on the window it belongs to)
    for (const auto& [column, row] : m_shown)
        m_view.viewport()->update(QRect(column * tilePixels, row * tilePixels, tilePixels, tilePixels));
    m_shown.clear();
    clear();
    if (!item) {
        m_below = QImage();
        m_above = QImage();
        m_scratch = QImage();
    }
}

void DragBackdrop::clear()
{
    m_tiles.clear();
}

void DragBackdrop::invalidate(const QRectF& sceneRect)
{
    if (m_tiles.empty())
        return;
    // antialiased strokes reach a pixel beyond the rectangle they are said to cover
    const QRect device = m_transform.mapRect(sceneRect).toAlignedRect().adjusted(-1, -1, 1, 1);
    const QRect inView = device.intersected(m_view.viewport()->rect());
    if (inView.isEmpty())
        return;
    forEachTile(inView, [this](int column, int row) { m_tiles.erase({column, row}); });
}

void DragBackdrop::repainted(const QGraphicsItem& item, const QGraphicsScene* scene, const QRectF& sceneRect)
{
    if (liftedViews == 0 || !scene)
        return;
    for (QGraphicsView* view : scene->views())
        if (DragBackdrop* backdrop = of(view->viewport()); backdrop && backdrop->m_lifted && backdrop->m_lifted != &item)
            backdrop->invalidate(item.sceneTransform().mapRect(sceneRect));
}

bool DragBackdrop::inUse(const QWidget* viewport)
{
    if (liftedViews == 0)
        return false;
    const DragBackdrop* backdrop = of(viewport);
    return backdrop && backdrop->inUse();
}

void DragBackdrop::ensureImages()
{
    const double ratio = m_view.viewport()->devicePixelRatioF();
    const QSize size = m_view.viewport()->size() * ratio;
    if (m_below.size() == size && m_below.devicePixelRatio() == ratio)
        return;
    m_tiles.clear();
    for (QImage* image : {&m_below, &m_above, &m_scratch}) {
        *image = QImage(size, QImage::Format_ARGB32_Premultiplied);
        image->setDevicePixelRatio(ratio);
    }
}

void DragBackdrop::paintTile(int column, int row)
{
    if (!m_tiles.insert({column, row}).second)
        return;
    const QRect pixels(column * tilePixels, row * tilePixels, tilePixels, tilePixels);
    const QRectF scene = m_transform.inverted().mapRect(QRectF(pixels));
    const double z = m_lifted->zValue();
    constexpr double infinity = std::numeric_limits<double>::infinity();
    const QRectF source = inImagePixels(pixels, m_scratch.devicePixelRatio());
    // painted unclipped into the scratch image and the tile copied from there: a clip would cut
    // the strokes where it ends, and Qt shades an antialiased stroke cut there otherwise
    auto paint = [&](QImage& into, const QColor& ground, double zAbove, double zBelow) {
        {
            QPainter painter(&m_scratch);
            painter.setCompositionMode(QPainter::CompositionMode_Source);
            painter.fillRect(pixels, ground);
            painter.setCompositionMode(QPainter::CompositionMode_SourceOver);
            painter.setWorldTransform(m_transform);
            if (ground.alpha() == 255)
                m_background(&painter, scene);
            m_curves(&painter, scene, zAbove, zBelow);
        }
        QPainter painter(&into);
        painter.setCompositionMode(QPainter::CompositionMode_Source);
        painter.drawImage(QRectF(pixels), m_scratch, source);
    };
    paint(m_below, Qt::white, -infinity, z);
    paint(m_above, Qt::transparent, z, infinity);
    ++m_tilesPainted;
}

bool DragBackdrop::paint(QPainter* painter, const QRectF& rect)
{
    m_inUse = false;
    if (!m_lifted)
        return false;
    const QTransform now = m_view.viewportTransform();
    if (now != m_transform) {  // zoomed or scrolled: every tile shows another part of the scene
        m_tiles.clear();
        m_transform = now;
    }
    m_inUse = true;
    ensureImages();
    const QRect device = now.mapRect(rect).toAlignedRect().intersected(m_view.viewport()->rect());
    if (device.isEmpty())
        return true;
    forEachTile(device, [this](int column, int row) {
        paintTile(column, row);
        m_shown.insert({column, row});
    });
    const QRectF source = inImagePixels(device, m_below.devicePixelRatio());
    const auto copy = [&](const QImage& image) {
        painter->save();
        painter->resetTransform();
        painter->drawImage(QRectF(device), image, source);
        painter->restore();
    };
    copy(m_below);
    // the lifted curve, as its layer draws it
    if (m_lifted->isVisible()) {
        const QTransform item = m_lifted->sceneTransform();
        const QRectF exposed = item.inverted().mapRect(rect);
        if (m_lifted->boundingRect().intersects(exposed)) {
            painter->save();
            painter->setWorldTransform(item * painter->worldTransform());
            QStyleOptionGraphicsItem option;
            option.exposedRect = exposed;
            m_lifted->paint(painter, &option, m_view.viewport());
            painter->restore();
        }
    }
    copy(m_above);
    return true;
}

}  // namespace curves::view
