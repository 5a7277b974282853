// CurveScene: the Measure tool. The first click picks a place (a point of the current curve, a
// place on a curve, or the grid), the second another; the read-out gives their distance, the
// line's angle in the view, the arc length between them when both are on one curve, and the
// radius of curvature at the first when it is on a curve. It stays until the next measurement.

#include "view/curve_scene.h"

#include "engine/analysis.h"
#include "view/handles_item.h"
#include "view/measure_item.h"

#include <cmath>
#include <numbers>

namespace curves::view {

namespace {

QString number(double v)
{
    return QString::number(v, 'g', 7);
}

// The curve between two places, sampled for drawing (scene coordinates).
QPainterPath pathBetween(const engine::PiecewiseCurve& curve, const Projection& view, int segA, double tA, int segB, double tB)
{
    if (segB < segA || (segB == segA && tB < tA)) {
        std::swap(segA, segB);
        std::swap(tA, tB);
    }
    QPainterPath path(view.toScene(curve.point(segA, tA)));
    constexpr int samples = 24;
    for (int s = segA; s <= segB; ++s) {
        const double from = s == segA ? tA : 0.0, to = s == segB ? tB : 1.0;
        for (int k = 1; k <= samples; ++k)
            path.lineTo(view.toScene(curve.point(s, from + (to - from) * k / samples)));
    }
    return path;
}

// The osculating circle at a place, projected (empty where the curve is straight).
QPainterPath osculatingCircle(const engine::PiecewiseCurve& curve, const Projection& view, int segment, double t, double radius)
{
    const engine::Vec3 n = engine::principalNormal(curve, segment, t);
    const engine::Vec3 d = curve.derivative(segment, t);
    if (!std::isfinite(radius) || n.isZero() || !(d.norm() > 0.0))
        return {};
    const engine::Vec3 p = curve.point(segment, t), centre = p + radius * n, tangent = d.normalized();
    QPainterPath circle;
    constexpr int steps = 96;
    for (int k = 0; k <= steps; ++k) {
        const double a = 2.0 * std::numbers::pi * k / steps;
        const QPointF q = view.toScene(centre + radius * (-std::cos(a) * n + std::sin(a) * tangent));
        k == 0 ? circle.moveTo(q) : circle.lineTo(q);
    }
    return circle;
}

}  // namespace

CurveScene::MeasurePick CurveScene::measurePick(const QPointF& pos, Qt::KeyboardModifiers modifiers) const
{
    MeasurePick pick;
    if (auto handle = handleAt(pos); handle && handle->kind == HandleRef::Kind::Point)
        if (const model::CurveData* c = m_document.curve(m_handles->curve())) {
            pick.at = c->spec.points[std::size_t(handle->index)];
            pick.scene = m_projection.toScene(pick.at);
            if (const engine::PiecewiseCurve* curve = m_document.solved(c->id)) {
                // an interpolated point is also a place on the curve
                if (const auto on = engine::nearestPoint(*curve, pick.at); on && on->distance < 1e-9 * (1.0 + pick.at.norm()))
                    pick.onCurve = CurveHit{c->id, on->segment, on->t};
            }
            return pick;
        }
    if (const auto target = objectSnap(pos, modifiers); target && target->kind != SnapTarget::Kind::Nearest) {
        pick.at = target->point;
        pick.scene = target->scene;
        pick.onCurve = curveAt(target->scene);  // a midpoint or crossing is a place on a curve too
        if (pick.onCurve)
            if (const engine::PiecewiseCurve* curve = m_document.solved(pick.onCurve->id);
                !curve || QLineF(m_projection.toScene(curve->point(pick.onCurve->segment, pick.onCurve->t)), pick.scene).length() > 1e-7 * (1.0 + pick.at.norm()))
                pick.onCurve.reset();  // it is not on that curve (a control point beside it)
        return pick;
    }
    if (auto hit = curveAt(pos))
        if (const engine::PiecewiseCurve* curve = m_document.solved(hit->id)) {
            pick.at = curve->point(hit->segment, hit->t);
            pick.scene = m_projection.toScene(pick.at);
            pick.onCurve = hit;
            return pick;
        }
    pick.scene = snapped(pos, modifiers);
    pick.at = m_projection.fromScene(pick.scene);
    return pick;
}

void CurveScene::showMeasure(const MeasurePick& from, const MeasurePick& to, bool complete)
{
    Measurement m;
    m.from = from.at;
    m.to = to.at;
    const engine::Vec3 d = to.at - from.at;
    m.distance = d.norm();
    const int h = m_projection.horizontal(), v = m_projection.vertical();
    m.angleDegrees = m.distance > 0.0 ? std::atan2(d[v], d[h]) * 180.0 / std::numbers::pi : 0.0;
    MeasureItem::Readout shape;
    shape.from = from.scene;
    shape.to = to.scene;
    shape.complete = complete;
    const QString unit = m_unit.isEmpty() ? QString() : QStringLiteral(" ") + m_unit;
    shape.lines << tr("distance %1%2").arg(number(m.distance), unit)
                << tr("angle %1°   Δ%2 %3, Δ%4 %5")
                       .arg(QString::number(m.angleDegrees, 'f', 2), Projection::axisName(h), number(d[h]), Projection::axisName(v), number(d[v]));
    if (from.onCurve)
        if (const engine::PiecewiseCurve* curve = m_document.solved(from.onCurve->id)) {
            const double kappa = std::abs(engine::curvature(*curve, from.onCurve->segment, from.onCurve->t));
            m.radius = kappa > 0.0 ? 1.0 / kappa : std::numeric_limits<double>::infinity();
            shape.circle = osculatingCircle(*curve, m_projection, from.onCurve->segment, from.onCurve->t, *m.radius);
            shape.lines << (std::isfinite(*m.radius) ? tr("radius of curvature at the first place %1%2").arg(number(*m.radius), unit)
                                                     : tr("straight at the first place (no curvature)"));
            if (to.onCurve && to.onCurve->id == from.onCurve->id) {
                m.arcLength = engine::arcLength(*curve, from.onCurve->segment, from.onCurve->t, to.onCurve->segment, to.onCurve->t);
                shape.arc = pathBetween(*curve, m_projection, from.onCurve->segment, from.onCurve->t, to.onCurve->segment, to.onCurve->t);
                const model::CurveData* c = m_document.curve(from.onCurve->id);
                shape.lines << tr("along %1 %2%3").arg(c ? c->name : QString(), number(*m.arcLength), unit);
            }
        }
    m_measure->setReadout(shape);
    if (complete) {
        m_lastMeasurement = m;
        emit message(shape.lines.join(QStringLiteral("; ")));
    }
}

void CurveScene::measurePress(const QPointF& pos, Qt::KeyboardModifiers modifiers)
{
    const MeasurePick pick = measurePick(pos, modifiers);
    if (!m_measureStart) {
        m_measureStart = pick;
        m_lastMeasurement.reset();
        showMeasure(pick, pick, false);
        return;
    }
    const MeasurePick from = *m_measureStart;
    m_measureStart.reset();
    showMeasure(from, pick, true);
}

void CurveScene::measureMove(const QPointF& pos, Qt::KeyboardModifiers modifiers)
{
    if (m_measureStart)
        showMeasure(*m_measureStart, measurePick(pos, modifiers), false);
}

void CurveScene::clearMeasure()
{
    m_measureStart.reset();
    m_lastMeasurement.reset();
    m_measure->clear();
}

}  // namespace curves::view
