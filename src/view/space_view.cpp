#include "view/space_view.h"

#include "model/drawing_bounds.h"
#include "model/point_drag.h"

#include <QContextMenuEvent>
#include <QHBoxLayout>
#include <QKeyEvent>
#include <QMouseEvent>
#include <QToolButton>
#include <QWheelEvent>

#include <algorithm>
#include <cmath>
#include <limits>

namespace curves::view {

namespace {

using engine::Vec3;

constexpr double hitPixels = 7.0;
constexpr double curveHitPixels = 5.0;
constexpr double clickSlopPixels = 3.0;
constexpr double perspectiveTolerancePixels = 1.0 / 3.0;

double distanceToSegment(const QPointF& p, const QPointF& a, const QPointF& b)
{
    const QPointF ab = b - a;
    const double length2 = QPointF::dotProduct(ab, ab);
    const double s = length2 > 0.0 ? std::clamp(QPointF::dotProduct(p - a, ab) / length2, 0.0, 1.0) : 0.0;
    const QPointF d = p - (a + s * ab);
    return std::hypot(d.x(), d.y());
}

}  // namespace

SpaceView::SpaceView(const model::Document& document, model::Editor& editor, model::Selection& selection, QWidget* parent)
    : QWidget(parent), m_document(document), m_editor(editor), m_selection(selection)
{
    setObjectName(QStringLiteral("spaceView"));
    setFocusPolicy(Qt::StrongFocus);
    setMouseTracking(true);
    setAttribute(Qt::WA_OpaquePaintEvent);
    setMinimumSize(120, 90);
    m_camera.setView(engine::StandardView::Iso);
    buildButtons();
    auto repaint = [this] { update(); };
    auto moved = [this] {  // the drawing's box may have changed: measured again at the next paint
        m_box.reset();
        update();
    };
    connect(&document, &model::Document::modelAboutToBeReset, this, [this] { endGesture(false); });
    connect(&document, &model::Document::modelReset, this, [this] {  // the window fits the views afterwards
        m_paths.clear();
        m_box.reset();
    });
    connect(&document, &model::Document::geometryChanged, this, [this](model::CurveId id) { forget(id); });
    connect(&document, &model::Document::curveAboutToBeRemoved, this, [this](model::CurveId id) {
        if (m_drag && m_drag->curve() == id)
            endGesture(false);
    });
    connect(&document, &model::Document::curveRemoved, this, [this](model::CurveId id) { forget(id); });
    connect(&document, &model::Document::curveInserted, this, moved);
    connect(&document, &model::Document::curveMoved, this, repaint);
    connect(&document, &model::Document::pointsChanged, this, moved);
    connect(&document, &model::Document::curveChanged, this, moved);
    connect(&selection, &model::Selection::currentCurveChanged, this, repaint);
    connect(&selection, &model::Selection::pointsSelectionChanged, this, repaint);
}

SpaceView::~SpaceView() = default;

void SpaceView::buildButtons()
{
    m_buttons = new QWidget(this);
    auto* row = new QHBoxLayout(m_buttons);
    row->setContentsMargins(0, 0, 0, 0);
    row->setSpacing(2);
    auto button = [this, row](const QString& name, const QString& text, const QString& tip) {
        auto* b = new QToolButton(m_buttons);
        b->setObjectName(name);
        b->setText(text);
        b->setToolTip(tip);
        b->setAutoRaise(true);
        b->setFocusPolicy(Qt::NoFocus);
        row->addWidget(b);
        return b;
    };
    const std::pair<engine::StandardView, const char*> views[] = {
        {engine::StandardView::Top, "Top"}, {engine::StandardView::Front, "Front"},
        {engine::StandardView::Right, "Right"}, {engine::StandardView::Iso, "Iso"}};
    for (const auto& [view, name] : views) {
        QToolButton* b = button(QStringLiteral("spaceView%1").arg(QLatin1String(name)), tr(name),
                                tr("Look at the drawing from the %1").arg(view == engine::StandardView::Iso ? tr("south-east, isometric") : tr(name).toLower()));
        connect(b, &QToolButton::clicked, this, [this, view = view] { setStandardView(view); });
    }
    QToolButton* perspective = button(QStringLiteral("spaceViewPerspective"), tr("Persp"), tr("Perspective instead of orthographic"));
    perspective->setCheckable(true);
    connect(perspective, &QToolButton::toggled, this, &SpaceView::setPerspective);
    QToolButton* fit = button(QStringLiteral("spaceViewFit"), tr("Fit"), tr("Zoom to fit the drawing"));
    connect(fit, &QToolButton::clicked, this, &SpaceView::zoomToFit);
}

void SpaceView::setCamera(const SpaceCamera& camera)
{
    const QSizeF viewport = m_camera.viewport;
    m_camera = camera;
    m_camera.viewport = viewport;
    if (auto* b = findChild<QToolButton*>(QStringLiteral("spaceViewPerspective")))
        b->setChecked(camera.perspective);
    cameraMoved(true);
}

void SpaceView::setStandardView(engine::StandardView view)
{
    m_camera.setView(view);
    cameraMoved(false);
}

void SpaceView::setPerspective(bool on)
{
    if (m_camera.perspective == on)
        return;
    m_camera.perspective = on;
    if (auto* b = findChild<QToolButton*>(QStringLiteral("spaceViewPerspective")))
        b->setChecked(on);
    cameraMoved(false);
}

void SpaceView::setShowGrid(bool show)
{
    m_showGrid = show;
    update();
}

void SpaceView::setActivePane(bool active)
{
    m_activePane = active;
    update();
}

void SpaceView::fitUntilUserNavigates()
{
    m_autoFit = true;
    zoomToFit();
}

engine::Box SpaceView::contentBox() const
{
    if (!m_box)
        m_box = model::visibleDrawingBox(m_document);
    return *m_box;
}

void SpaceView::zoomToFit()
{
    const bool keep = m_autoFit;
    m_camera.fit(contentBox());
    cameraMoved(false);
    m_autoFit = keep;
}

void SpaceView::zoomIn()
{
    m_camera.zoomAt(QPointF(width() / 2.0, height() / 2.0), 1.25);
    cameraMoved(true);
}

void SpaceView::zoomOut()
{
    m_camera.zoomAt(QPointF(width() / 2.0, height() / 2.0), 1.0 / 1.25);
    cameraMoved(true);
}

void SpaceView::cameraMoved(bool byUser)
{
    if (byUser)
        m_autoFit = false;
    m_paths.clear();
    update();
    emit cameraChanged();
}

void SpaceView::forget(model::CurveId id)
{
    m_paths.erase(id);
    m_box.reset();
    update();
}

const QPainterPath& SpaceView::pathOf(const model::CurveData& curve)
{
    auto [it, added] = m_paths.try_emplace(curve.id);
    if (!added)
        return it->second;
    const engine::PiecewiseCurve* solved = m_document.solved(curve.id);
    if (!solved || solved->bezier().empty())
        return it->second;
    QPainterPath& path = it->second;
    const engine::ViewOrientation o = m_camera.orientation();
    if (!m_camera.perspective) {
        // exact: the view of each piece is the Bézier of its viewed control points
        const auto screen = [&](const Vec3& p) { return *m_camera.toScreen(p, o); };
        path.moveTo(screen(solved->bezier().front().p0));
        for (const engine::CubicBezier& z : solved->bezier())
            path.cubicTo(screen(z.c1), screen(z.c2), screen(z.p3));
        return path;
    }
    // perspective maps lines to lines but not Béziers to Béziers: a polyline within a third of a
    // pixel, broken where the curve passes behind the eye
    bool open = false;
    auto visit = [&](const Vec3& p) {
        const std::optional<QPointF> q = m_camera.toScreen(p, o);
        if (!q)
            open = false;
        else if (!open) {
            path.moveTo(*q);
            open = true;
        } else {
            path.lineTo(*q);
        }
    };
    for (const engine::CubicBezier& z : solved->bezier()) {
        double scale = 0.0;
        for (const Vec3& c : {z.p0, z.c1, z.c2, z.p3})
            scale = std::max(scale, m_camera.scaleAt(c));
        if (!open)
            visit(z.p0);
        engine::flattenPiece(z, perspectiveTolerancePixels / scale, visit);
    }
    return path;
}

std::optional<int> SpaceView::pointAt(const QPointF& pos) const
{
    const model::CurveData* c = m_document.curve(m_selection.currentCurve());
    if (!c || !c->visible)
        return std::nullopt;
    const engine::ViewOrientation o = m_camera.orientation();
    std::optional<int> best;
    double bestDistance = hitPixels, bestDepth = -std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < c->spec.points.size(); ++i) {
        const std::optional<QPointF> q = m_camera.toScreen(c->spec.points[i], o);
        if (!q)
            continue;
        const double d = std::hypot(q->x() - pos.x(), q->y() - pos.y());
        const double depth = o.apply(c->spec.points[i]).z();
        // the nearest; of points drawn on each other, the one in front
        if (d < bestDistance - 0.5 || (d <= bestDistance + 0.5 && d <= hitPixels && depth > bestDepth)) {
            best = int(i);
            bestDistance = std::min(d, bestDistance);
            bestDepth = depth;
        }
    }
    return best;
}

model::CurveId SpaceView::curveAt(const QPointF& pos)
{
    const auto& curves = m_document.project().curves;
    // the topmost first: the current curve is drawn last, then the others in reverse order
    std::vector<const model::CurveData*> order;
    if (const model::CurveData* current = m_document.curve(m_selection.currentCurve()))
        order.push_back(current);
    for (auto it = curves.rbegin(); it != curves.rend(); ++it)
        if (it->id != m_selection.currentCurve())
            order.push_back(&*it);
    for (const model::CurveData* c : order) {
        if (!c->visible)
            continue;
        const QPainterPath& path = pathOf(*c);
        if (!path.controlPointRect().adjusted(-curveHitPixels, -curveHitPixels, curveHitPixels, curveHitPixels).contains(pos))
            continue;
        for (const QPolygonF& polygon : path.toSubpathPolygons())
            for (qsizetype i = 1; i < polygon.size(); ++i)
                if (distanceToSegment(pos, polygon[i - 1], polygon[i]) <= curveHitPixels)
                    return c->id;
    }
    return {};
}

bool SpaceView::event(QEvent* event)
{
    // during a drag of points the keyboard belongs to the drag, as in the 2-D views: no shortcut
    // (Undo, Delete, ...) changes the document under it; Escape cancels
    if (event->type() == QEvent::ShortcutOverride && (m_gesture == Gesture::Points || m_gesture == Gesture::Refused)) {
        event->accept();
        return true;
    }
    return QWidget::event(event);
}

void SpaceView::resizeEvent(QResizeEvent* event)
{
    QWidget::resizeEvent(event);
    m_camera.viewport = size();
    m_buttons->adjustSize();
    m_buttons->move(width() - m_buttons->width() - 4, height() - m_buttons->height() - 4);  // the name is on top
    if (m_autoFit)
        zoomToFit();
    else
        cameraMoved(false);
}

void SpaceView::mousePressEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    setFocus(Qt::MouseFocusReason);
    if (m_gesture != Gesture::None)
        return;
    m_pressPos = m_lastPos = pos;
    m_cameraAtPress = m_camera;
    const bool shift = event->modifiers() & Qt::ShiftModifier;
    if (event->button() == Qt::MiddleButton) {
        m_gesture = shift ? Gesture::Pan : Gesture::Orbit;
    } else if (event->button() == Qt::LeftButton) {
        if (const std::optional<int> point = pointAt(pos))
            beginPointDrag(*point, event->modifiers());
        else
            m_gesture = shift ? Gesture::Pan : Gesture::Click;  // an orbit once it moves
    }
    event->accept();
}

void SpaceView::mouseMoveEvent(QMouseEvent* event)
{
    const QPointF pos = event->position();
    switch (m_gesture) {
    case Gesture::Click:
        if (std::hypot(pos.x() - m_pressPos.x(), pos.y() - m_pressPos.y()) < clickSlopPixels)
            break;
        m_gesture = Gesture::Orbit;
        [[fallthrough]];
    case Gesture::Orbit:
        m_camera.orbit(pos - m_lastPos);
        cameraMoved(true);
        break;
    case Gesture::Pan:
        m_camera.pan(pos - m_lastPos);
        cameraMoved(true);
        break;
    case Gesture::Points: dragPointsTo(pos); break;
    case Gesture::Refused:
    case Gesture::None: break;
    }
    m_lastPos = pos;
    event->accept();
}

void SpaceView::mouseReleaseEvent(QMouseEvent* event)
{
    if (m_gesture == Gesture::Click && m_addTool) {
        emit message(tr("Points are added in the Top, Front and Right views (a point where the depth is known); "
                        "here they are selected and moved"));
    } else if (m_gesture == Gesture::Click) {
        // a click, not an orbit: pick a curve, or clear the points' selection
        if (const model::CurveId hit = curveAt(event->position()); hit.isValid() && (event->modifiers() & Qt::ControlModifier))
            m_selection.toggleCurve(hit);
        else if (hit.isValid())
            m_selection.setCurrentCurve(hit);
        else if (!(event->modifiers() & (Qt::ShiftModifier | Qt::ControlModifier)))
            m_selection.clearPoints();
    }
    endGesture(true);
    event->accept();
}

void SpaceView::wheelEvent(QWheelEvent* event)
{
    const double steps = event->angleDelta().y() / 120.0;
    if (steps != 0.0) {
        m_camera.zoomAt(event->position(), std::pow(1.2, steps));
        cameraMoved(true);
    }
    event->accept();
}

void SpaceView::keyPressEvent(QKeyEvent* event)
{
    if (event->key() == Qt::Key_Escape && m_gesture != Gesture::None) {
        cancelGesture();
        event->accept();
        return;
    }
    QWidget::keyPressEvent(event);
}

void SpaceView::contextMenuEvent(QContextMenuEvent* event)
{
    const QPointF pos = event->pos();
    const std::optional<int> point = pointAt(pos);
    const model::CurveId curve = point ? m_selection.currentCurve() : curveAt(pos);
    if (point && !m_selection.isSelected(*point))
        m_selection.selectPoints({*point});
    if (curve.isValid())
        m_selection.setCurrentCurve(curve);
    emit contextMenuWanted(event->globalPos(), curve, point.value_or(-1), -1, 0.0);  // no segment: no Insert Point here
}

void SpaceView::cancelGesture()
{
    if (m_gesture == Gesture::Orbit || m_gesture == Gesture::Pan) {
        const QSizeF viewport = m_camera.viewport;
        m_camera = m_cameraAtPress;
        m_camera.viewport = viewport;
        cameraMoved(false);
    }
    endGesture(false);
}

void SpaceView::beginPointDrag(int index, Qt::KeyboardModifiers modifiers)
{
    const model::CurveData* c = m_document.curve(m_selection.currentCurve());
    if (!c)
        return;
    if (modifiers & (Qt::ShiftModifier | Qt::ControlModifier))
        m_selection.selectPoints({index}, model::Selection::Mode::Toggle);
    else if (!m_selection.isSelected(index))
        m_selection.selectPoints({index});
    if (!m_selection.isSelected(index))
        return;  // toggled off: nothing to drag
    std::vector<int> indices = m_selection.points();
    std::erase(indices, index);
    indices.insert(indices.begin(), index);  // the grabbed point first: the others keep their offsets to it
    m_drag = m_editor.beginPointDrag(c->id, std::move(indices));
    if (m_drag) {
        m_gesture = Gesture::Points;
        return;
    }
    m_gesture = Gesture::Refused;
    setCursor(Qt::ForbiddenCursor);
    emit message(tr("%1 is locked: unlock it in the Curves panel to edit it").arg(c->name));
}

void SpaceView::dragPointsTo(const QPointF& pos)
{
    const model::CurveData* c = m_drag ? m_document.curve(m_drag->curve()) : nullptr;
    if (!c)
        return;
    const auto starts = m_drag->starts();
    Vec3 delta;
    if (engine::isGraphKind(c->spec.kind)) {
        // a graph y(x) stays in z = 0: the cursor's ray meets that plane
        const auto onPlane = [&](const QPointF& at) -> std::optional<Vec3> {
            const SpaceCamera::Ray ray = m_camera.rayThrough(at);
            if (std::abs(ray.direction.z()) < 1e-3)
                return std::nullopt;
            return ray.origin + ray.direction * ((starts.front().z() - ray.origin.z()) / ray.direction.z());
        };
        const auto from = onPlane(m_pressPos), to = onPlane(pos);
        if (!from || !to) {
            emit message(tr("%1 is a graph y(x): it moves in the x–y plane, which this view sees edge-on").arg(c->name));
            return;
        }
        delta = *to - *from;
        delta.z() = 0.0;
    } else {
        delta = m_camera.movedOnScreen(starts.front(), pos - m_pressPos) - starts.front();
    }
    std::vector<Vec3> to;
    to.reserve(starts.size());
    for (const Vec3& start : starts)
        to.push_back(start + delta);
    m_drag->moveTo(std::move(to));
}

void SpaceView::endGesture(bool commit)
{
    if (m_drag) {
        if (commit)
            m_drag->commit();
        else
            m_drag->cancel();
        m_drag.reset();
    }
    if (m_gesture == Gesture::Refused)
        unsetCursor();
    m_gesture = Gesture::None;
}

}  // namespace curves::view
