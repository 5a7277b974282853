// CurveScene: dragging points and handles (live, one undo step, Escape cancels), snapping to the
// grid and the drawing's objects, placing points with the Add tool or typed coordinates, and the
// rubber band.

#include "view/curve_scene.h"

#include "model/point_drag.h"
#include "view/curve_path_item.h"
#include "view/drag_backdrop.h"
#include "view/kind_ghosts_item.h"
#include "view/snap_mark_item.h"

#include <QGraphicsRectItem>
#include <QGraphicsView>

#include <cmath>
#include <limits>

namespace curves::view {

QPointF CurveScene::snapped(const QPointF& p, Qt::KeyboardModifiers modifiers) const
{
    if (const auto target = objectSnap(p, modifiers))
        return target->scene;
    if (!m_snap || (modifiers & Qt::AltModifier) || !(m_gridStep > 0))
        return p;
    return {std::round(p.x() / m_gridStep) * m_gridStep, std::round(p.y() / m_gridStep) * m_gridStep};
}

std::optional<SnapTarget> CurveScene::objectSnap(const QPointF& p, Qt::KeyboardModifiers modifiers) const
{
    std::optional<SnapTarget> target;
    if (m_objectSnap && !(modifiers & Qt::AltModifier))
        target = findObjectSnap(m_document, m_projection, p, snapPixels * m_pixel, m_snapExclusion);
    if (target)
        m_snapMark->show(*target);  // the mark is no part of the scene's state
    else
        m_snapMark->setVisible(false);
    return target;
}

void CurveScene::paintCurves(QPainter* painter, const QRectF& sceneRect, double zAbove, double zBelow) const
{
    m_groups.paintCurves(painter, sceneRect, zAbove, zBelow);
}

void CurveScene::liftForDrag(CurvePathItem* item)
{
    for (QGraphicsView* view : views())
        if (DragBackdrop* backdrop = DragBackdrop::of(view->viewport()))
            backdrop->lift(item);
}

void CurveScene::connectLiveEdits()
{
    using model::Document;
    connect(&m_document, &Document::liveEditBegan, this, [this](model::CurveId id) {
        CurvePathItem* item = itemOf(id);
        // the pictures hold what layers draw, under what is drawn above every curve; the ghosts of
        // other kinds lie under the curves, and a curve in a pixmap cache is drawn by Qt itself,
        // so with either the stacking would change
        if (!item || !item->drawnByLayer() || m_document.curveCount() < 2 || m_ghosts->isVisible() || m_groups.anyPaintsItself())
            return;
        liftForDrag(item);
    });
    connect(&m_document, &Document::liveEditEnded, this, [this] { liftForDrag(nullptr); });
    // a curve that comes, goes or changes rows changes the stacking the pictures hold
    connect(&m_document, &Document::modelAboutToBeReset, this, [this] { liftForDrag(nullptr); });
    connect(&m_document, &Document::curveAboutToBeInserted, this, [this] { liftForDrag(nullptr); });
    connect(&m_document, &Document::curveAboutToBeRemoved, this, [this] { liftForDrag(nullptr); });
    connect(&m_document, &Document::curveAboutToBeMoved, this, [this] { liftForDrag(nullptr); });
}

void CurveScene::beginHandleDrag(const HandleRef& handle, const QPointF& pos, Qt::KeyboardModifiers modifiers)
{
    const model::CurveData* c = m_document.curve(m_handles->curve());
    if (!c)
        return;
    const bool extend = modifiers & (Qt::ShiftModifier | Qt::ControlModifier);
    if (handle.kind == HandleRef::Kind::Point) {
        if (extend)
            m_selection.selectPoints({handle.index}, model::Selection::Mode::Toggle);
        else if (!m_selection.isSelected(handle.index))
            m_selection.selectPoints({handle.index});
        if (!m_selection.isSelected(handle.index))
            return;  // toggled off: nothing to drag
    }
    m_drag = {};
    m_drag.active = true;
    m_drag.handle = handle;
    m_drag.pressPos = pos;
    if (handle.kind == HandleRef::Kind::Point) {
        std::vector<int> indices = m_selection.points();
        // the grabbed point first: it is the one that snaps
        std::erase(indices, handle.index);
        indices.insert(indices.begin(), handle.index);
        m_snapExclusion = {c->id, indices};
        m_drag.live = m_editor.beginPointDrag(c->id, std::move(indices));
    } else {
        m_snapExclusion = {c->id, {}};
        m_drag.live = m_editor.beginTangentDrag(c->id, handle.index);
    }
    if (!m_drag.live)
        refuseDrag(*c);
}

void CurveScene::refuseDrag(const model::CurveData& curve)
{
    m_drag.refused = true;
    for (QGraphicsView* view : views())
        view->viewport()->setCursor(Qt::ForbiddenCursor);
    emit message(tr("%1 is locked: unlock it in the Curves panel to edit it").arg(curve.name));
}

void CurveScene::dragTo(const QPointF& pos, Qt::KeyboardModifiers modifiers)
{
    model::PointDrag* live = m_drag.live.get();
    const model::CurveData* c = live ? m_document.curve(live->curve()) : nullptr;
    if (!c)
        return;
    const auto starts = live->starts();
    if (m_drag.handle.kind == HandleRef::Kind::Tangent) {
        const engine::Vec3& p = c->spec.points[std::size_t(m_drag.handle.index)];
        const QPointF knob = snapped(HandlesItem::tangentKnob(p, starts.front(), m_projection) + (pos - m_drag.pressPos), modifiers);
        // the knob keeps its depth: the tangent's depth component is unchanged
        live->moveTo({keepPlanar(*c, 3.0 * (m_projection.fromScene(knob, p + starts.front() / 3.0) - p))});
        return;
    }
    // the grabbed point snaps; the others keep their offsets to it
    const QPointF grabbed = m_projection.toScene(starts.front());
    const QPointF delta = snapped(grabbed + (pos - m_drag.pressPos), modifiers) - grabbed;
    std::vector<engine::Vec3> to;
    to.reserve(starts.size());
    for (const engine::Vec3& start : starts)
        to.push_back(keepPlanar(*c, m_projection.fromScene(m_projection.toScene(start) + delta, start)));
    live->moveTo(std::move(to));
}

engine::Vec3 CurveScene::keepPlanar(const model::CurveData& curve, engine::Vec3 p)
{
    // any other plane curve becomes 3-D when a point leaves its plane (in the same undo step)
    if (engine::isGraphKind(curve.spec.kind) && p.z() != 0.0) {
        p.z() = 0.0;
        emit message(tr("%1 is a graph y(x): it stays in the x–y plane").arg(curve.name));
    }
    return p;
}

engine::Vec3 CurveScene::placedAt(const model::CurveData& curve, const QPointF& at)
{
    // at the depth of the curve's point nearest to the click, as the view sees it
    engine::Vec3 p = m_projection.fromScene(at);
    double best = std::numeric_limits<double>::infinity();
    for (const engine::Vec3& q : curve.spec.points) {
        const QPointF d = m_projection.toScene(q) - at;
        if (const double d2 = d.x() * d.x() + d.y() * d.y(); d2 < best) {
            best = d2;
            p[m_projection.depth()] = q[m_projection.depth()];
        }
    }
    return keepPlanar(curve, p);
}

void CurveScene::endDrag(bool commit)
{
    if (m_drag.band)
        delete m_drag.bandItem;
    if (m_drag.live && commit)
        m_drag.live->commit();
    if (m_drag.refused)
        for (QGraphicsView* view : views())
            view->viewport()->unsetCursor();
    m_drag = {};  // an uncommitted drag cancels itself: the undo stack is as it was
    m_snapExclusion = {};
    m_snapMark->setVisible(false);
}

void CurveScene::cancelGesture()
{
    if (m_drag.active)
        endDrag(false);
    cancelTransform();
}

void CurveScene::addPointAt(const QPointF& pos, Qt::KeyboardModifiers modifiers)
{
    const QPointF at = snapped(pos, modifiers);
    const model::CurveData* c = m_document.curve(m_selection.currentCurve());
    if (c && !c->locked) {
        m_editor.appendPoint(c->id, placedAt(*c, at));
        m_selection.selectPoints({int(m_document.curve(c->id)->spec.points.size()) - 1});
        return;
    }
    const model::CurveId id = m_editor.addCurve(m_newCurveKind, {m_projection.fromScene(at)});
    m_selection.setCurrentCurve(id);
    m_selection.selectPoints({0});
}

void CurveScene::addTypedPoint(const engine::Vec3& p)
{
    const model::CurveData* c = m_document.curve(m_selection.currentCurve());
    if (c && !c->locked) {
        const engine::Vec3 at = keepPlanar(*c, p);
        m_editor.appendPoint(c->id, at);
        m_selection.selectPoints({int(m_document.curve(c->id)->spec.points.size()) - 1});
        return;
    }
    const model::CurveId id = m_editor.addCurve(m_newCurveKind, {engine::isGraphKind(m_newCurveKind) ? engine::Vec3(p.x(), p.y(), 0.0) : p});
    m_selection.setCurrentCurve(id);
    m_selection.selectPoints({0});
}

engine::Vec3 CurveScene::lastPlacedPoint() const
{
    const model::CurveData* c = m_document.curve(m_selection.currentCurve());
    if (!c || c->spec.points.empty())
        return engine::Vec3::Zero();
    // a closed Bézier curve ends in two controls: its last anchor is three back
    const auto& points = c->spec.points;
    if (c->spec.kind == engine::CurveKind::Bezier && c->spec.closed && points.size() >= 3)
        return points[points.size() - 3];
    return points.back();
}

void CurveScene::finishBand(const QPointF& pos)
{
    const QRectF rect = QRectF(m_drag.pressPos, pos).normalized();
    const bool additive = m_drag.additive;
    endDrag(false);
    m_selection.selectPoints(m_handles->pointsIn(rect), additive ? model::Selection::Mode::Add : model::Selection::Mode::Replace);
}

}  // namespace curves::view
