// CurveScene: the Transform tool. A frame around the selection (whole curves, else the selected
// points, else the current curve, as the Transform dialog picks them); dragging a corner scales,
// a side stretches, the knob above rotates, the result drawn faint over the curves until the
// button is let go. Pressed and let go without moving, the grip follows the cursor until a
// click. During either, typing a number (degrees, or a factor) and Enter applies it exactly;
// Esc cancels. The window applies the map (transformRequested) as one undo step.

#include "view/curve_scene.h"

#include "engine/analysis.h"
#include "model/drawing_bounds.h"
#include "view/transform_frame_item.h"

#include <QKeyEvent>
#include <QLineF>
#include <QLocale>

namespace curves::view {

namespace {

// A typed value: "1.5", "-30", "2,5" (a decimal comma), "1e-3".
std::optional<double> typedNumber(const QString& typed)
{
    bool ok = false;
    const double value = QLocale::c().toDouble(QString(typed).replace(QLatin1Char(','), QLatin1Char('.')), &ok);
    return ok ? std::optional(value) : std::nullopt;
}

QPainterPath mappedCurve(const engine::PiecewiseCurve& curve, const engine::AffineMap& map, const Projection& view)
{
    QPainterPath path;
    const auto& pieces = curve.bezier();
    if (pieces.empty())
        return path;
    path.moveTo(view.toScene(map(pieces.front().p0)));
    for (const engine::CubicBezier& z : pieces)  // an affine image of a Bézier piece is the piece of the images
        path.cubicTo(view.toScene(map(z.c1)), view.toScene(map(z.c2)), view.toScene(map(z.p3)));
    return path;
}

}  // namespace

void CurveScene::connectTransformTool()
{
    const auto refresh = [this] {
        if (m_tool == Tool::Transform && !m_transform.active)
            refreshTransformFrame();
    };
    connect(&m_selection, &model::Selection::currentCurveChanged, this, refresh);
    connect(&m_selection, &model::Selection::pointsSelectionChanged, this, refresh);
    connect(&m_selection, &model::Selection::curvesSelectionChanged, this, refresh);
    connect(&m_document, &model::Document::geometryChanged, this, refresh);
    connect(&m_document, &model::Document::pointsChanged, this, refresh);
    connect(&m_document, &model::Document::modelReset, this, refresh);
    connect(&m_document, &model::Document::curveRemoved, this, refresh);
}

void CurveScene::refreshTransformFrame()
{
    if (m_tool != Tool::Transform) {
        m_transformFrame->setFrame(std::nullopt);
        return;
    }
    const model::Selection::ShapeTarget target = m_selection.shapeTarget();
    const engine::Box box = model::shapeTargetBox(m_document, target);
    if (box.isEmpty() || (target.pointsOf.isValid() && target.points.size() < 2)) {
        m_transformFrame->setFrame(std::nullopt);  // one point has nothing to turn or scale
        return;
    }
    const QRectF frame = QRectF(m_projection.toScene(box.min), m_projection.toScene(box.max)).normalized();
    m_transform.depth = 0.5 * (box.min[m_projection.depth()] + box.max[m_projection.depth()]);
    m_transformFrame->setFrame(frame);
}

bool CurveScene::transformPress(const QPointF& pos, Qt::KeyboardModifiers modifiers)
{
    if (m_transform.active && m_transform.sticky) {  // the click that ends a following grip
        finishTransform(dragAmount(m_transform.frame, m_transform.grip, m_transform.pressPos, pos,
                                   modifiers & Qt::ControlModifier, modifiers & Qt::ShiftModifier));
        return true;
    }
    const std::optional<QRectF>& frame = m_transformFrame->frame();
    if (!frame)
        return false;
    const Grip grip = gripAt(*frame, pos, m_pixel);
    if (grip == Grip::None)
        return false;
    m_transform = {true, false, grip, pos, *frame, m_transform.depth, {}};
    transformMove(pos, modifiers);
    return true;
}

void CurveScene::transformMove(const QPointF& pos, Qt::KeyboardModifiers modifiers)
{
    if (!m_transform.active) {
        const std::optional<QRectF>& frame = m_transformFrame->frame();
        m_transformFrame->setHotGrip(frame ? gripAt(*frame, pos, m_pixel) : Grip::None);
        return;
    }
    if (!m_transform.typed.isEmpty())
        return;  // a typed value holds until Enter or Esc
    previewTransform(dragAmount(m_transform.frame, m_transform.grip, m_transform.pressPos, pos,
                                modifiers & Qt::ControlModifier, modifiers & Qt::ShiftModifier),
                     pos);
}

void CurveScene::transformRelease(const QPointF& pos, Qt::KeyboardModifiers modifiers)
{
    if (m_transform.sticky)
        return;
    if (QLineF(pos, m_transform.pressPos).length() < 3.0 * m_pixel || !m_transform.typed.isEmpty()) {
        m_transform.sticky = true;  // a click on a grip: it follows the cursor, or takes a typed value
        emit message(m_transform.grip == Grip::Rotate ? tr("Rotate: move and click, or type an angle in degrees and press Enter")
                                                      : tr("Scale: move and click, or type a factor and press Enter"));
        return;
    }
    finishTransform(dragAmount(m_transform.frame, m_transform.grip, m_transform.pressPos, pos,
                               modifiers & Qt::ControlModifier, modifiers & Qt::ShiftModifier));
}

bool CurveScene::transformKey(QKeyEvent* event)
{
    const QString text = event->text();
    switch (event->key()) {
    case Qt::Key_Escape: cancelTransform(); return true;
    case Qt::Key_Backspace: m_transform.typed.chop(1); break;
    case Qt::Key_Return:
    case Qt::Key_Enter: {
        const std::optional<double> value = typedNumber(m_transform.typed);
        const std::optional<GestureAmount> amount =
            value ? typedAmount(m_transform.frame, m_transform.grip, *value, event->modifiers() & Qt::ShiftModifier) : std::nullopt;
        if (!amount) {
            emit message(tr("\"%1\" is not %2").arg(m_transform.typed, m_transform.grip == Grip::Rotate ? tr("an angle") : tr("a factor other than 0")));
            return true;
        }
        finishTransform(amount);
        return true;
    }
    default:
        if (text.size() != 1 || !(text.front().isDigit() || QStringLiteral(".,-+eE").contains(text.front())))
            return true;  // no other key acts while a grip is held
        m_transform.typed += text;
    }
    const std::optional<double> value = typedNumber(m_transform.typed);
    const std::optional<GestureAmount> amount = value ? typedAmount(m_transform.frame, m_transform.grip, *value, false) : std::nullopt;
    if (m_transform.typed.isEmpty())
        m_transformFrame->clearPreview();
    else if (amount)
        previewTransform(amount, m_transform.pressPos);
    else  // "-" or "1e" on the way to a number
        m_transformFrame->setPreview({}, (m_transform.grip == Grip::Rotate ? tr("Rotate by %1°") : tr("Scale by %1")).arg(m_transform.typed),
                                     m_transform.pressPos);
    return true;
}

void CurveScene::previewTransform(const std::optional<GestureAmount>& amount, const QPointF& at)
{
    if (!amount) {
        m_transformFrame->setPreview({}, {}, at);
        return;
    }
    const engine::AffineMap map = gestureMap(*amount, m_projection, m_transform.depth);
    QPainterPath shapes;
    const model::Selection::ShapeTarget target = m_selection.shapeTarget();
    if (const model::CurveData* c = m_document.curve(target.pointsOf)) {
        const double r = 3.0 * m_pixel;
        for (int i : target.points) {
            const QPointF q = m_projection.toScene(map(c->spec.points[std::size_t(i)]));
            shapes.addEllipse(q, r, r);
        }
    } else {
        for (model::CurveId id : target.curves)
            if (const engine::PiecewiseCurve* solved = m_document.solved(id))
                shapes.addPath(mappedCurve(*solved, map, m_projection));
    }
    const QString label = gestureDescription(*amount, m_transform.grip);
    m_transformFrame->setPreview(std::move(shapes), label, at);
    emit message(label);
}

void CurveScene::finishTransform(const std::optional<GestureAmount>& amount)
{
    const double depth = m_transform.depth;
    const Grip grip = m_transform.grip;
    cancelTransform();  // the gesture is over before the window applies it (it may ask first)
    if (!amount)
        return;
    emit transformRequested(gestureMap(*amount, m_projection, depth), gestureDescription(*amount, grip));
    refreshTransformFrame();
}

void CurveScene::cancelTransform()
{
    if (!m_transform.active)
        return;
    m_transform.active = false;
    m_transform.sticky = false;
    m_transform.typed.clear();
    m_transformFrame->clearPreview();
    m_transformFrame->setHotGrip(Grip::None);
    refreshTransformFrame();
}

}  // namespace curves::view
