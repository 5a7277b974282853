#include "view/curve_groups.h"

#include "view/drag_backdrop.h"
#include "view/scene_coordinates.h"

#include <QGraphicsScene>
#include <QStyleOptionGraphicsItem>

#include <algorithm>
#include <limits>

namespace curves::view {

namespace {

constexpr int filledRows = 256;  // a group's rows when the items come all at once or at the end
constexpr int largestRows = 1024;  // a group that grows past this by insertions is split

}  // namespace

CurveLayer::CurveLayer()
{
    setFlag(ItemUsesExtendedStyleOption);  // the exposed rectangle, not the whole layer
    // its bounds hold its children's (hold, fitChildren): Qt then keeps the children out of the
    // scene's index and looks among them only where a lookup meets the layer
    setFlag(ItemContainsChildrenInShape);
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
    paintChildren(painter, option, widget, -infinity, infinity);
}

void CurveLayer::paintChildren(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget, double zAbove, double zBelow)
{
    const QRectF exposed = option->exposedRect;
    for (QGraphicsItem* child : childItems()) {  // by z: the rows' order
        const double z = child->zValue();
        if (z <= zAbove)
            continue;
        if (z >= zBelow)
            break;
        if ((child->flags() & ItemHasNoContents) && child->isVisible() && child->boundingRect().intersects(exposed))
            child->paint(painter, option, widget);
    }
}

void CurveLayer::hold(const QRectF& childBounds)
{
    if (childBounds.isEmpty() || m_bounds.contains(childBounds))
        return;
    prepareGeometryChange();
    m_bounds = m_bounds.isEmpty() ? childBounds : m_bounds.united(childBounds);
}

void CurveLayer::fitChildren()
{
    QRectF bounds;
    for (const QGraphicsItem* child : childItems())
        bounds = bounds.united(child->boundingRect());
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

void CurveGroups::fill(const std::vector<QGraphicsItem*>& items)
{
    for (std::size_t at = 0; at < items.size(); at += filledRows) {
        auto* group = new CurveLayer;
        group->setZValue(double(at));
        const std::size_t end = std::min(items.size(), at + filledRows);
        for (std::size_t k = at; k < end; ++k)
            items[k]->setParentItem(group);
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
            g.item->paintChildren(painter, &option, nullptr, zAbove, zBelow);
        }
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
    const QList<QGraphicsItem*> children = m_groups[g].item->childItems();  // in stacking order: by row
    const qsizetype keep = children.size() / 2;
    const std::size_t upper = newGroup(g + 1);
    for (qsizetype k = keep; k < children.size(); ++k)
        children[k]->setParentItem(m_groups[upper].item);
    m_groups[upper].rows = int(children.size() - keep);
    m_groups[g].rows -= m_groups[upper].rows;
    m_groups[g].item->fitChildren();
}

void CurveGroups::insert(int row, QGraphicsItem* item)
{
    const std::size_t g = groupForNew(row);
    item->setParentItem(m_groups[g].item);  // enters the scene with its group
    ++m_groups[g].rows;
    restackGroups(g + 1);
}

void CurveGroups::dropIfEmpty(std::size_t g)
{
    if (m_groups[g].rows > 0) {
        m_groups[g].item->fitChildren();  // a row left: its bounds may shrink
        return;
    }
    delete m_groups[g].item;
    m_groups.erase(m_groups.begin() + std::ptrdiff_t(g));
}

void CurveGroups::remove(int row)
{
    if (m_groups.empty())
        return;
    const std::size_t g = placeOf(row).group;
    --m_groups[g].rows;
    dropIfEmpty(g);
    restackGroups(g);
}

void CurveGroups::move(int from, int to, QGraphicsItem* item)
{
    if (m_groups.empty())
        return;
    const std::size_t g = placeOf(from).group;
    item->setParentItem(nullptr);  // out of every group first, so a split counts only its rows
    --m_groups[g].rows;
    dropIfEmpty(g);
    const std::size_t target = groupForNew(to);
    item->setParentItem(m_groups[target].item);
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
