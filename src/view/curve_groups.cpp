#include "view/curve_groups.h"

#include "view/curve_path_item.h"
#include "view/drag_backdrop.h"
#include "view/scene_coordinates.h"

#include <QGraphicsScene>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <limits>

namespace curves::view {

CurveLayer::CurveLayer()
{
    setFlag(ItemUsesExtendedStyleOption);  // the exposed rectangle, not the whole layer
    // its bounds hold its children's (hold, fitCurves): Qt then keeps the cached curves out of
    // the scene's index and looks among them only where a lookup meets the layer
    setFlag(ItemContainsChildrenInShape);
}

CurveLayer::~CurveLayer()
{
    for (CurvePathItem* curve : m_curves)
        if (curve->parentItem() != this)  // Qt deletes its children itself
            delete curve;
}

int CurveLayer::type() const
{
    return CurveLayerType;
}

void CurveLayer::paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget)
{
    if (DragBackdrop::inUse(widget))
        return;  // the view paints this frame from its tiles, the dragged curve among them
    constexpr double infinity = std::numeric_limits<double>::infinity();
    paintCurves(painter, option, widget, -infinity, infinity);
}

void CurveLayer::paintCurves(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget, double zAbove, double zBelow)
{
    const QRectF exposed = option->exposedRect;
    for (CurvePathItem* curve : curves()) {
        const double z = curve->zValue();
        if (z <= zAbove)
            continue;
        if (z >= zBelow)
            break;
        if (curve->drawnByLayer() && curve->isVisible() && curve->boundingRect().intersects(exposed))
            curve->paint(painter, option, widget);
    }
}

void CurveLayer::adopt(CurvePathItem* curve)
{
    if (!m_curves.empty() && curve->zValue() < m_curves.back()->zValue())
        m_sorted = false;
    m_curves.push_back(curve);
    curve->setLayer(this);
}

void CurveLayer::release(CurvePathItem* curve)
{
    // from the end: an undone import takes its curves back last first
    if (const auto at = std::find(m_curves.rbegin(), m_curves.rend(), curve); at != m_curves.rend())
        m_curves.erase(std::next(at).base());
    curve->setLayer(nullptr);
}

std::vector<CurvePathItem*> CurveLayer::releaseAbove(std::size_t keep)
{
    (void)curves();  // sorted
    std::vector<CurvePathItem*> above(m_curves.begin() + std::ptrdiff_t(std::min(keep, m_curves.size())), m_curves.end());
    m_curves.resize(m_curves.size() - above.size());
    for (CurvePathItem* curve : above)
        curve->setLayer(nullptr);
    return above;
}

const std::vector<CurvePathItem*>& CurveLayer::curves() const
{
    if (!m_sorted) {  // rows keep their order as z shifts, so this is rare: a curve moved
        std::stable_sort(m_curves.begin(), m_curves.end(),
                         [](const CurvePathItem* a, const CurvePathItem* b) { return a->zValue() < b->zValue(); });
        m_sorted = true;
    }
    return m_curves;
}

bool CurveLayer::paintsCurveItself() const
{
    const QList<QGraphicsItem*> cached = childItems();  // only the curves Qt paints
    return std::any_of(cached.begin(), cached.end(), [](const QGraphicsItem* c) { return c->isVisible(); });
}

void CurveLayer::hold(const QRectF& curveBounds)
{
    if (curveBounds.isEmpty() || m_bounds.contains(curveBounds))
        return;
    prepareGeometryChange();
    m_bounds = m_bounds.isEmpty() ? curveBounds : m_bounds.united(curveBounds);
}

void CurveLayer::fitCurves()
{
    QRectF bounds;
    for (const CurvePathItem* curve : m_curves)
        bounds = bounds.united(curve->boundingRect());
    if (bounds == m_bounds)
        return;
    prepareGeometryChange();
    m_bounds = bounds;
}

void CurveGroups::clear()
{
    for (const Group& g : m_groups)
        delete g.item;  // and its children; a few hundred top-level items leave the scene quickly
    m_groups.clear();
}

void CurveGroups::fill(const std::vector<CurvePathItem*>& items)
{
    for (std::size_t at = 0; at < items.size(); at += filledRows) {
        auto* group = new CurveLayer;
        group->setZValue(double(at));
        const std::size_t end = std::min(items.size(), at + filledRows);
        for (std::size_t k = at; k < end; ++k)
            group->adopt(items[k]);
        m_groups.push_back({group, int(end - at)});
    }
    for (const Group& g : m_groups)
        m_scene.addItem(g.item);
}

void CurveGroups::paintCurves(QPainter* painter, const QRectF& sceneRect, double zAbove, double zBelow) const
{
    QStyleOptionGraphicsItem option;
    for (const Group& g : m_groups)  // in stacking order
        if (g.item->isVisible() && g.item->boundingRect().intersects(sceneRect)) {
            option.exposedRect = g.item->sceneTransform().inverted().mapRect(sceneRect);
            g.item->paintCurves(painter, &option, nullptr, zAbove, zBelow);
        }
}

bool CurveGroups::anyPaintsItself() const
{
    return std::any_of(m_groups.begin(), m_groups.end(), [](const Group& g) { return g.item->paintsCurveItself(); });
}

CurveGroups::Place CurveGroups::placeOf(int row) const
{
    int first = 0;
    for (std::size_t g = 0; g < m_groups.size(); ++g) {  // a few hundred groups at 1e5 curves
        if (row < first + m_groups[g].rows)
            return {g, first};
        first += m_groups[g].rows;
    }
    return {m_groups.size() - 1, first - m_groups.back().rows};
}

std::size_t CurveGroups::newGroup(std::size_t at)
{
    auto* group = new CurveLayer;
    m_scene.addItem(group);
    m_groups.insert(m_groups.begin() + std::ptrdiff_t(at), {group, 0});
    return at;
}

std::size_t CurveGroups::groupForNew(int row)
{
    if (m_groups.empty())
        return newGroup(0);
    if (row == 0)
        return m_groups.front().rows >= largestRows ? newGroup(0) : 0;
    auto [g, first] = placeOf(row - 1);
    const bool atItsEnd = row == first + m_groups[g].rows;
    if (atItsEnd && m_groups[g].rows >= filledRows && g + 1 == m_groups.size())
        return newGroup(g + 1);  // appends fill groups one after another
    if (m_groups[g].rows >= largestRows) {
        split(g);
        if (row - first >= m_groups[g].rows)
            ++g;
    }
    return g;
}

void CurveGroups::split(std::size_t g)
{
    const std::size_t upper = newGroup(g + 1);
    const std::vector<CurvePathItem*> moving = m_groups[g].item->releaseAbove(m_groups[g].item->curves().size() / 2);
    for (CurvePathItem* curve : moving)
        m_groups[upper].item->adopt(curve);
    m_groups[upper].rows = int(moving.size());
    m_groups[g].rows -= m_groups[upper].rows;
    m_groups[g].item->fitCurves();
}

void CurveGroups::insert(int row, CurvePathItem* item)
{
    const std::size_t g = groupForNew(row);
    m_groups[g].item->adopt(item);
    ++m_groups[g].rows;
    restackGroups(g + 1);
}

void CurveGroups::dropIfEmpty(std::size_t g)
{
    if (m_groups[g].rows > 0) {
        m_groups[g].item->fitCurves();  // a row left: its bounds may shrink
        return;
    }
    delete m_groups[g].item;
    m_groups.erase(m_groups.begin() + std::ptrdiff_t(g));
}

void CurveGroups::remove(int row, CurvePathItem* item)
{
    if (m_groups.empty())
        return;
    const std::size_t g = placeOf(row).group;
    m_groups[g].item->release(item);
    --m_groups[g].rows;
    dropIfEmpty(g);
    restackGroups(g);
}

void CurveGroups::move(int from, int to, CurvePathItem* item)
{
    if (m_groups.empty())
        return;
    const std::size_t g = placeOf(from).group;
    m_groups[g].item->release(item);  // out of every group first, so a split counts only its rows
    --m_groups[g].rows;
    dropIfEmpty(g);
    const std::size_t target = groupForNew(to);
    m_groups[target].item->adopt(item);
    ++m_groups[target].rows;
    restackGroups(0);
}

void CurveGroups::restackGroups(std::size_t from)
{
    int first = 0;
    for (std::size_t k = 0; k < m_groups.size(); ++k) {
        if (k >= from && m_groups[k].item->zValue() != first)
            m_groups[k].item->setZValue(first);
        first += m_groups[k].rows;
    }
}

}  // namespace curves::view
