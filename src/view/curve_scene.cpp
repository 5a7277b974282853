#include "view/curve_scene.h"

#include "engine/analysis.h"
#include "model/drawing_bounds.h"
#include "model/point_drag.h"
#include "view/curve_path_item.h"
#include "view/joint_marks_item.h"
#include "view/kind_ghosts_item.h"
#include "view/measure_item.h"
#include "view/snap_mark_item.h"
#include "view/transform_frame_item.h"
#include "view/scene_coordinates.h"

#include <QGraphicsRectItem>
#include <QGraphicsSceneContextMenuEvent>
#include <QGraphicsSceneMouseEvent>
#include <QGraphicsView>
#include <QKeyEvent>

#include <algorithm>
#include <cmath>

namespace curves::view {

QString planeName(Plane plane)
{
    switch (plane) {
    case Plane::Top: return CurveScene::tr("Top");
    case Plane::Front: return CurveScene::tr("Front");
    case Plane::Right: return CurveScene::tr("Right");
    }
    return {};
}

CurveScene::CurveScene(const model::Document& document, model::Editor& editor, model::Selection& selection,
                       QObject* parent)
    : QGraphicsScene(parent), m_document(document), m_editor(editor), m_selection(selection)
{
    // a BSP index: a repaint looks up the items it exposes in O(log M) instead of asking all
    setItemIndexMethod(QGraphicsScene::BspTreeIndex);
    m_handles = new HandlesItem(document, selection, m_projection);
    QGraphicsScene::addItem(m_handles);
    m_marks = new JointMarksItem(document, m_projection);
    QGraphicsScene::addItem(m_marks);
    m_ghosts = new KindGhostsItem(document, m_projection);
    QGraphicsScene::addItem(m_ghosts);
    m_measure = new MeasureItem;
    QGraphicsScene::addItem(m_measure);
    m_cursorMarker = new QGraphicsEllipseItem(-5, -5, 10, 10);
    m_cursorMarker->setFlag(QGraphicsItem::ItemIgnoresTransformations);  // ten pixels at every zoom
    m_cursorMarker->setPen(QPen(QColor(255, 127, 14), 2));
    m_cursorMarker->setBrush(QColor(255, 127, 14, 90));
    m_cursorMarker->setZValue(1e6 + 2);
    m_cursorMarker->setVisible(false);
    QGraphicsScene::addItem(m_cursorMarker);
    m_snapMark = new SnapMarkItem;
    QGraphicsScene::addItem(m_snapMark);
    m_transformFrame = new TransformFrameItem;
    QGraphicsScene::addItem(m_transformFrame);
    using model::Document;
    // a drag ends before its curve or document goes (so it can still put its points back)
    connect(&document, &Document::modelAboutToBeReset, this, &CurveScene::cancelGesture);
    connect(&document, &Document::modelReset, this, &CurveScene::clearMeasure);  // it measured the old drawing
    connect(&document, &Document::curveAboutToBeRemoved, this, [this](model::CurveId id) {
        if (m_drag.live && m_drag.live->curve() == id)
            cancelGesture();
    });
    connect(&document, &Document::modelReset, this, &CurveScene::rebuildItems);
    // the stacking follows the rows; only the rows a change shifted are stacked again (an append,
    // as an import makes thousands of, restacks one item)
    connect(&document, &Document::curveInserted, this, [this](model::CurveId id, int row) {
        CurvePathItem* item = makeItem(id);
        item->setZValue(row);
        m_items.emplace(id, item);
        m_groups.insert(row, item);
        cover(*item);
        restack(row + 1);
    });
    connect(&document, &Document::curveRemoved, this, [this](model::CurveId id, int row) {
        if (auto it = m_items.find(id); it != m_items.end()) {
            m_groups.remove(row, it->second);  // its layer repaints where it drew it
            delete it->second;
            m_items.erase(it);
        }
        restack(row);
    });
    connect(&document, &Document::curveMoved, this, [this](model::CurveId id, int from, int to) {
        if (CurvePathItem* item = itemOf(id))
            m_groups.move(from, to, item);
        restack(std::min(from, to), std::max(from, to) + 1);
    });
    // each notification updates exactly what it names: geometry, the polygon, handles, style
    connect(&document, &Document::geometryChanged, this, [this](model::CurveId id, int first, int count) {
        if (CurvePathItem* item = itemOf(id)) {
            item->refreshSegments(first, count);
            cover(*item);
            if (m_showComb)
                fitCombScale(false);
        }
        if (id == m_selection.currentCurve() && m_marks->isVisible())
            m_marks->refresh();
        if (id == m_selection.currentCurve() && m_ghosts->isVisible())
            m_ghosts->refresh();
    });
    connect(&document, &Document::pointsChanged, this, [this](model::CurveId id, int first, int last) {
        if (CurvePathItem* item = itemOf(id))
            item->refreshPoints(first, last);
        if (id == m_handles->curve())
            m_handles->refreshPoints(first, last);  // only the moved handles repaint
    });
    auto countChanged = [this](model::CurveId id) {
        if (id == m_handles->curve())
            m_handles->refresh();
    };
    connect(&document, &Document::pointsInserted, this, countChanged);
    connect(&document, &Document::pointsRemoved, this, countChanged);
    connect(&document, &Document::curveChanged, this, [this](model::CurveId id, model::CurveChanges changes) {
        using model::CurveChange;
        // geometry arrives through geometryChanged; a name or a lock changes nothing drawn
        if (CurvePathItem* item = itemOf(id)) {
            if (changes & CurveChange::Visibility) {
                item->setVisible(m_document.curve(id)->visible);
                if (m_showComb)
                    fitCombScale(false);  // the automatic scale follows the visible curves
            }
            if (changes & CurveChange::Style)
                item->refreshStyle();
        }
        const model::CurveChanges handleShapes = CurveChange::Points | CurveChange::Kind | CurveChange::Closed |
                                                 CurveChange::Dimension | CurveChange::Visibility;
        if (id == m_handles->curve() && (changes & handleShapes))
            m_handles->refresh();
        else if (id == m_handles->curve() && (changes & CurveChange::Nodes))
            m_handles->update();  // the anchors' marks show their node types
        if (id == m_selection.currentCurve() && (changes & CurveChange::Visibility)) {
            m_marks->refresh();
            m_ghosts->refresh();
        }
    });
    connect(&selection, &model::Selection::currentCurveChanged, this, &CurveScene::onCurrentCurveChanged);
    connect(&selection, &model::Selection::curvesSelectionChanged, this, &CurveScene::highlightSelectedCurves);
    connect(&selection, &model::Selection::pointsSelectionChanged, this, [this] { m_handles->update(); });
    connectTransformTool();
    connectLiveEdits();
    rebuildItems();
}

CurveScene::~CurveScene()
{
    cancelGesture();  // puts a dragged point back while the items that hear of it still exist
    liftForDrag(nullptr);
}

void CurveScene::rebuildItems()
{
    cancelGesture();
    m_groups.clear();  // and every curve item with them
    m_items.clear();
    std::vector<CurvePathItem*> made;
    made.reserve(std::size_t(m_document.curveCount()));
    for (const model::CurveData& c : m_document.project().curves) {
        CurvePathItem* item = makeItem(c.id);
        item->setZValue(double(made.size()));  // stacked by row
        m_items.emplace(c.id, item);
        made.push_back(item);
    }
    m_groups.fill(made);
    setSceneRect(withRoom(drawingRect()));
    onCurrentCurveChanged(m_selection.currentCurve());
}

// The scene's rectangle is set, never left to Qt: unset, Qt computes it from every item's
// bounds in stacking order after each change (a sort of all curves, 0.6 s at 1e5 of them), and
// the item index partitions it, so it follows the drawing with room to grow.
QRectF CurveScene::withRoom(const QRectF& drawing)
{
    if (!drawing.isValid() || drawing.isEmpty())
        return QRectF(drawing.center() - QPointF(500, 500), QSizeF(1000, 1000));
    const double room = 0.5 * std::max(drawing.width(), drawing.height());
    return drawing.adjusted(-room, -room, room, room);
}

void CurveScene::cover(const CurvePathItem& item)
{
    const QRectF bounds = item.sceneBoundingRect();
    if (!sceneRect().contains(bounds))  // rare: a drag or an insert beyond the drawing's room
        setSceneRect(withRoom(sceneRect().united(bounds)));
}

CurvePathItem* CurveScene::itemOf(model::CurveId id) const
{
    const auto it = m_items.find(id);
    return it == m_items.end() ? nullptr : it->second;
}

CurvePathItem* CurveScene::makeItem(model::CurveId id)
{
    auto* item = new CurvePathItem(m_document, id, m_projection);
    item->setShowControlPolygon(m_showPolygon);
    item->setCombScale(m_combScale);
    item->setShowComb(m_showComb);
    item->setVisible(m_document.curve(id)->visible);
    item->setCurrent(id == m_selection.currentCurve());
    const auto& chosen = m_selection.curves();
    item->setHighlighted(chosen.size() > 1 && std::find(chosen.begin(), chosen.end(), id) != chosen.end());
    item->setPixelSize(m_pixel);
    return item;
}

void CurveScene::restack(int first, int last)
{
    last = last < 0 ? m_document.curveCount() : std::min(last, m_document.curveCount());
    for (int row = std::max(first, 0); row < last; ++row)
        if (auto it = m_items.find(m_document.curveAt(row).id); it != m_items.end())
            it->second->setZValue(row);
}

void CurveScene::onCurrentCurveChanged(model::CurveId id)
{
    for (auto& [curve, item] : m_items)
        item->setCurrent(curve == id);
    m_handles->setCurve(id);
    m_marks->setCurve(id);
    m_ghosts->setCurve(id);
}

void CurveScene::setCursorMarker(std::optional<engine::Vec3> at)
{
    if (at)
        m_cursorMarker->setPos(m_projection.toScene(*at));
    m_cursorMarker->setVisible(at.has_value());
}

std::optional<QPointF> CurveScene::cursorMarker() const
{
    return m_cursorMarker->isVisible() ? std::optional<QPointF>(m_cursorMarker->pos()) : std::nullopt;
}

void CurveScene::trackCurrentCurve(const QPointF& pos)
{
    const engine::PiecewiseCurve* curve = m_document.solved(m_selection.currentCurve());
    const engine::Vec3 query = m_projection.fromScene(pos);
    const auto near = curve ? engine::nearestPoint(*curve, query, m_projection.depth()) : std::nullopt;
    constexpr double reachPixels = 12.0;
    if (near && near->distance <= reachPixels * m_pixel)
        emit currentCurveHovered(near->segment, near->t);
    else
        emit currentCurveHovered(-1, 0.0);
}

void CurveScene::highlightSelectedCurves()
{
    const std::vector<model::CurveId>& chosen = m_selection.curves();
    const bool several = chosen.size() > 1;
    for (auto& [curve, item] : m_items)
        item->setHighlighted(several && std::find(chosen.begin(), chosen.end(), curve) != chosen.end());
}

void CurveScene::setTool(Tool tool)
{
    cancelGesture();
    clearMeasure();
    m_snapMark->setVisible(false);
    m_tool = tool;
    refreshTransformFrame();
}

void CurveScene::setPixelSize(double sceneUnitsPerPixel)
{
    m_pixel = sceneUnitsPerPixel;
    m_handles->setPixelSize(sceneUnitsPerPixel);
    m_marks->setPixelSize(sceneUnitsPerPixel);
    m_ghosts->setPixelSize(sceneUnitsPerPixel);
    m_measure->setPixelSize(sceneUnitsPerPixel);
    m_transformFrame->setPixelSize(sceneUnitsPerPixel);
    for (auto& [id, item] : m_items)
        item->setPixelSize(sceneUnitsPerPixel);
}

void CurveScene::setShowContinuity(bool show)
{
    m_marks->setShown(show);
}

void CurveScene::setCompareKinds(bool show)
{
    m_ghosts->setShown(show);
}

void CurveScene::setShowControlPolygon(bool show)
{
    m_showPolygon = show;
    for (auto& [id, item] : m_items)
        item->setShowControlPolygon(show);
}

void CurveScene::setShowComb(bool show)
{
    m_showComb = show;
    for (auto& [id, item] : m_items)
        item->setShowComb(show);
    fitCombScale(true);
}

void CurveScene::setViewExtent(double sceneUnits)
{
    m_viewExtent = sceneUnits;
    fitCombScale(true);
}

void CurveScene::setCombScale(double scale)
{
    if (!(scale > 0.0) || !std::isfinite(scale))
        return;
    m_combAutomatic = false;
    applyCombScale(scale);
}

void CurveScene::setAutomaticCombScale()
{
    m_combAutomatic = true;
    fitCombScale(true);
}

void CurveScene::applyCombScale(double scale)
{
    m_combScale = scale;
    for (auto& [id, item] : m_items)
        item->setCombScale(scale);
    emit combScaleChanged(scale, m_combAutomatic);
}

void CurveScene::fitCombScale(bool exactly)
{
    if (!m_combAutomatic || !m_showComb || !(m_viewExtent > 0.0))
        return;
    double maxK = 0.0;
    for (const auto& [id, item] : m_items)
        if (item->isVisible())
            maxK = std::max(maxK, item->combMaxCurvature());
    if (!(maxK > 0.0))
        return;
    // the longest needle is a fixed fraction of the view; an edit rescales only when it leaves
    // [1/2, 2] of that, so a drag repaints its own chunks and the comb does not pump
    const double target = combViewFraction * m_viewExtent;
    const double longest = maxK * m_combScale;
    if (exactly || longest > 2.0 * target || longest < 0.5 * target)
        applyCombScale(target / maxK);
}

QRectF CurveScene::contentRect() const
{
    QRectF r;
    for (const auto& [id, item] : m_items)
        if (item->isVisible())
            r = r.united(item->boundingRect());
    return r.united(m_handles->boundingRect());
}

QRectF CurveScene::drawingRect() const
{
    // from the document, not the items' bounds: those are padded by a few pixels, in scene units
    // of whatever zoom the view had, and a fit from them would depend on the zoom before it
    return m_projection.sceneRect(model::visibleDrawingBox(m_document));
}

std::optional<HandleRef> CurveScene::handleAt(const QPointF& scenePos) const
{
    return m_handles->handleAt(scenePos);
}

std::optional<CurveScene::CurveHit> CurveScene::curveAt(const QPointF& scenePos) const
{
    const double reach = HandlesItem::hitPixels * m_pixel;
    const engine::Vec3 query = m_projection.fromScene(scenePos);
    for (int row = m_document.curveCount() - 1; row >= 0; --row) {  // topmost first
        const model::CurveData& c = m_document.curveAt(row);
        const engine::PiecewiseCurve* curve = m_document.solved(c.id);
        const auto it = m_items.find(c.id);
        if (!c.visible || !curve || it == m_items.end() ||
            !it->second->boundingRect().adjusted(-reach, -reach, reach, reach).contains(scenePos))
            continue;
        const auto nearest = engine::nearestPoint(*curve, query, m_projection.depth());  // as the view sees it
        if (!nearest)
            continue;
        const QPointF onCurve = m_projection.toScene(nearest->point);
        if (std::hypot(onCurve.x() - scenePos.x(), onCurve.y() - scenePos.y()) <= reach + c.style.width / 2)
            return CurveHit{c.id, nearest->segment, nearest->t};
    }
    return std::nullopt;
}

void CurveScene::setPlane(Plane plane)
{
    if (plane == m_projection.plane)
        return;
    cancelGesture();
    m_projection.plane = plane;
    rebuildItems();
    refreshTransformFrame();  // the selection's box as this plane sees it
    emit planeChanged(plane);
}

bool CurveScene::event(QEvent* event)
{
    // Qt answers the window's activation by sorting every item of the scene in stacking order to
    // tell the top-level ones, for panels and item focus, which this scene has none of: 0.3 s at
    // 100,000 curves each time a dialog opens or closes. Nothing here listens, so it ends here.
    if (event->type() == QEvent::WindowActivate || event->type() == QEvent::WindowDeactivate)
        return true;
    return QGraphicsScene::event(event);
}

void CurveScene::mousePressEvent(QGraphicsSceneMouseEvent* event)
{
    if (event->button() != Qt::LeftButton) {
        QGraphicsScene::mousePressEvent(event);
        return;
    }
    const QPointF pos = event->scenePos();
    if (m_tool == Tool::Measure) {
        measurePress(pos, event->modifiers());
        event->accept();
        return;
    }
    if (m_tool == Tool::Transform && transformPress(pos, event->modifiers())) {
        event->accept();
        return;
    }
    if (auto handle = handleAt(pos)) {
        beginHandleDrag(*handle, pos, event->modifiers());
        event->accept();
        return;
    }
    if (m_tool == Tool::Add) {
        addPointAt(pos, event->modifiers());
        event->accept();
        return;
    }
    if (auto hit = curveAt(pos)) {
        if (event->modifiers() & Qt::ControlModifier)
            m_selection.toggleCurve(hit->id);  // several whole curves, as in the Curves panel
        else
            m_selection.setCurrentCurve(hit->id);
        event->accept();
        return;
    }
    // empty space: a rubber band
    m_drag = {};
    m_drag.active = true;
    m_drag.band = true;
    m_drag.pressPos = pos;
    m_drag.additive = event->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier);
    m_drag.bandItem = new QGraphicsRectItem(QRectF(pos, pos));
    QPen pen(QColor(0, 120, 215), 0, Qt::DashLine);
    m_drag.bandItem->setPen(pen);
    m_drag.bandItem->setBrush(QColor(0, 120, 215, 30));
    m_drag.bandItem->setZValue(2e6);
    QGraphicsScene::addItem(m_drag.bandItem);
    event->accept();
}

void CurveScene::mouseMoveEvent(QGraphicsSceneMouseEvent* event)
{
    const QPointF pos = event->scenePos();
    emit cursorMoved(QPointF(pos.x(), -pos.y()));
    if (m_transform.active || m_tool == Tool::Transform) {
        transformMove(pos, event->modifiers());
    }
    if (m_transform.active) {
        // the frame's gesture has the mouse
    } else if (m_drag.active && m_drag.band) {
        m_drag.bandItem->setRect(QRectF(m_drag.pressPos, pos).normalized());
    } else if (m_drag.active && (event->buttons() & Qt::LeftButton)) {
        dragTo(pos, event->modifiers());
    } else if (m_tool == Tool::Measure) {
        measureMove(pos, event->modifiers());
        if (!m_measureStart)
            (void)measurePick(pos, event->modifiers());  // the mark shows where a click would measure from
    } else if (!event->buttons()) {
        m_handles->setHovered(handleAt(pos));
        if (m_tool == Tool::Add)
            (void)objectSnap(pos, event->modifiers());  // where a click would place the point
    }
    if (m_track && !event->buttons())
        trackCurrentCurve(pos);
    QGraphicsScene::mouseMoveEvent(event);
}

void CurveScene::mouseReleaseEvent(QGraphicsSceneMouseEvent* event)
{
    if (event->button() == Qt::LeftButton && m_transform.active) {
        transformRelease(event->scenePos(), event->modifiers());
        event->accept();
        return;
    }
    if (event->button() == Qt::LeftButton && m_drag.active) {
        if (m_drag.band)
            finishBand(event->scenePos());
        else
            endDrag(true);
        event->accept();
        return;
    }
    QGraphicsScene::mouseReleaseEvent(event);
}

void CurveScene::mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event)
{
    if (m_tool == Tool::Measure && event->button() == Qt::LeftButton) {
        measurePress(event->scenePos(), event->modifiers());  // two quick clicks are two places
        event->accept();
        return;
    }
    if (m_tool == Tool::Transform && event->button() == Qt::LeftButton && transformPress(event->scenePos(), event->modifiers())) {
        event->accept();  // a quick second click on a grip is a click, not an insertion
        return;
    }
    if (event->button() != Qt::LeftButton || handleAt(event->scenePos())) {
        QGraphicsScene::mouseDoubleClickEvent(event);
        return;
    }
    cancelGesture();
    if (auto hit = curveAt(event->scenePos())) {
        m_selection.setCurrentCurve(hit->id);
        if (auto index = m_editor.insertPointOnCurve(hit->id, hit->segment, hit->t))
            m_selection.selectPoints({*index});
        event->accept();
    }
}

void CurveScene::deleteSelectedPoints()
{
    const std::vector<int> points = m_selection.points();
    if (!points.empty() && m_editor.deletePoints(m_selection.currentCurve(), points))
        m_selection.clearPoints();
}

void CurveScene::nudgeSelection(double dx, double dy)
{
    const model::CurveData* c = m_document.curve(m_selection.currentCurve());
    if (!c || m_selection.points().empty())
        return;
    // right and up as the view shows them
    engine::Vec3 step = engine::Vec3::Zero();
    step[m_projection.horizontal()] = dx;
    step[m_projection.vertical()] = dy;
    std::vector<engine::Vec3> to;
    for (int i : m_selection.points())
        to.push_back(keepPlanar(*c, c->spec.points[std::size_t(i)] + step));
    m_editor.movePoints(c->id, m_selection.points(), std::move(to));
}

void CurveScene::keyPressEvent(QKeyEvent* event)
{
    if (m_transform.active && transformKey(event)) {
        event->accept();
        return;
    }
    if (m_drag.active && event->key() != Qt::Key_Escape) {
        event->accept();  // while a drag goes on, no key edits its curve under it
        return;
    }
    const double step = m_gridStep * ((event->modifiers() & Qt::ShiftModifier) ? 10.0 : 1.0);
    switch (event->key()) {
    case Qt::Key_Escape:
        if (m_drag.active)
            cancelGesture();
        else if (m_tool == Tool::Measure)
            clearMeasure();
        else
            m_selection.clearPoints();
        break;
    case Qt::Key_Delete:
    case Qt::Key_Backspace: deleteSelectedPoints(); break;
    case Qt::Key_Left: nudgeSelection(-step, 0); break;
    case Qt::Key_Right: nudgeSelection(step, 0); break;
    case Qt::Key_Up: nudgeSelection(0, step); break;
    case Qt::Key_Down: nudgeSelection(0, -step); break;
    default: QGraphicsScene::keyPressEvent(event); return;
    }
    event->accept();
}

void CurveScene::contextMenuEvent(QGraphicsSceneContextMenuEvent* event)
{
    const QPointF pos = event->scenePos();
    int point = -1;
    if (auto handle = handleAt(pos); handle && handle->kind == HandleRef::Kind::Point) {
        point = handle->index;
        if (!m_selection.isSelected(point))
            m_selection.selectPoints({point});
        emit contextMenuWanted(event->screenPos(), m_selection.currentCurve(), point, -1, 0.0);
        return;
    }
    if (auto hit = curveAt(pos)) {
        m_selection.setCurrentCurve(hit->id);
        emit contextMenuWanted(event->screenPos(), hit->id, -1, hit->segment, hit->t);
        return;
    }
    emit contextMenuWanted(event->screenPos(), model::CurveId{}, -1, -1, 0.0);
}

}  // namespace curves::view
