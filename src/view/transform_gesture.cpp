#include "view/transform_gesture.h"

#include <QCoreApplication>
#include <QLineF>

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>

namespace curves::view {

namespace {

// The grip across the frame from a scale grip: the point a corner or side scales about.
QPointF oppositeOf(const QRectF& frame, Grip grip)
{
    switch (grip) {
    case Grip::TopLeft: return frame.bottomRight();
    case Grip::TopRight: return frame.bottomLeft();
    case Grip::BottomRight: return frame.topLeft();
    case Grip::BottomLeft: return frame.topRight();
    case Grip::Top: return {frame.center().x(), frame.bottom()};
    case Grip::Bottom: return {frame.center().x(), frame.top()};
    case Grip::Left: return {frame.right(), frame.center().y()};
    case Grip::Right: return {frame.left(), frame.center().y()};
    default: return frame.center();
    }
}

QString number(double v)
{
    return QString::number(std::abs(v) < 5e-13 ? 0.0 : v, 'g', 6);
}

}  // namespace

QPointF gripPosition(const QRectF& frame, Grip grip, double pixel)
{
    const QPointF c = frame.center();
    switch (grip) {
    case Grip::Rotate: return {c.x(), frame.top() - rotateKnobPixels * pixel};
    case Grip::TopLeft: return frame.topLeft();
    case Grip::TopRight: return frame.topRight();
    case Grip::BottomRight: return frame.bottomRight();
    case Grip::BottomLeft: return frame.bottomLeft();
    case Grip::Top: return {c.x(), frame.top()};
    case Grip::Right: return {frame.right(), c.y()};
    case Grip::Bottom: return {c.x(), frame.bottom()};
    case Grip::Left: return {frame.left(), c.y()};
    case Grip::None: break;
    }
    return c;
}

bool isScaleGrip(Grip grip) noexcept
{
    return grip != Grip::None && grip != Grip::Rotate;
}

Grip gripAt(const QRectF& frame, const QPointF& pos, double pixel)
{
    const bool flatX = frame.width() < 1e-12, flatY = frame.height() < 1e-12;
    Grip best = Grip::None;
    double nearest = (gripPixels + 2.0) * pixel;
    for (Grip g : {Grip::Rotate, Grip::TopLeft, Grip::TopRight, Grip::BottomRight, Grip::BottomLeft, Grip::Top, Grip::Right,
                   Grip::Bottom, Grip::Left}) {
        // a frame flat in one direction cannot be scaled along it
        if ((flatX && (g == Grip::Left || g == Grip::Right || (isScaleGrip(g) && g != Grip::Top && g != Grip::Bottom))) ||
            (flatY && (g == Grip::Top || g == Grip::Bottom || (isScaleGrip(g) && g != Grip::Left && g != Grip::Right))))
            continue;
        if (const double d = QLineF(pos, gripPosition(frame, g, pixel)).length(); d < nearest) {
            nearest = d;
            best = g;
        }
    }
    return best;
}

std::optional<GestureAmount> dragAmount(const QRectF& frame, Grip grip, const QPointF& press, const QPointF& now, bool fine,
                                        bool aboutCentre)
{
    GestureAmount a;
    if (grip == Grip::Rotate) {
        a.pivot = frame.center();
        // the scene's y runs down: the view's counter-clockwise is the scene's clockwise
        const auto angleOf = [&](const QPointF& q) { return std::atan2(-(q.y() - a.pivot.y()), q.x() - a.pivot.x()); };
        double turn = std::remainder(angleOf(now) - angleOf(press), 2.0 * std::numbers::pi);
        if (fine) {
            const double step = std::numbers::pi / 12.0;
            turn = std::round(turn / step) * step;
        }
        a.angle = turn;
        return a;
    }
    if (!isScaleGrip(grip))
        return std::nullopt;
    a.pivot = aboutCentre ? frame.center() : oppositeOf(frame, grip);
    const QPointF from = press - a.pivot, to = now - a.pivot;
    const bool corner = grip == Grip::TopLeft || grip == Grip::TopRight || grip == Grip::BottomRight || grip == Grip::BottomLeft;
    if (corner) {
        const double along = QPointF::dotProduct(from, from);
        if (!(along > 0.0))
            return std::nullopt;
        a.sx = a.sy = QPointF::dotProduct(to, from) / along;  // the cursor's distance along the diagonal
    } else if (grip == Grip::Left || grip == Grip::Right) {
        if (from.x() == 0.0)
            return std::nullopt;
        a.sx = to.x() / from.x();
    } else {
        if (from.y() == 0.0)
            return std::nullopt;
        a.sy = to.y() / from.y();
    }
    if (a.sx == 0.0 || a.sy == 0.0 || !std::isfinite(a.sx) || !std::isfinite(a.sy))
        return std::nullopt;
    return a;
}

std::optional<GestureAmount> typedAmount(const QRectF& frame, Grip grip, double value, bool aboutCentre)
{
    if (!std::isfinite(value))
        return std::nullopt;
    GestureAmount a;
    if (grip == Grip::Rotate) {
        a.pivot = frame.center();
        a.angle = value * std::numbers::pi / 180.0;
        return a;
    }
    if (!isScaleGrip(grip) || value == 0.0)
        return std::nullopt;
    a.pivot = aboutCentre ? frame.center() : oppositeOf(frame, grip);
    if (grip != Grip::Top && grip != Grip::Bottom)
        a.sx = value;
    if (grip != Grip::Left && grip != Grip::Right)
        a.sy = value;
    return a;
}

engine::AffineMap gestureMap(const GestureAmount& amount, const Projection& projection, double depth)
{
    engine::Vec3 pivot = projection.fromScene(amount.pivot);
    pivot[projection.depth()] = depth;
    if (amount.sx == 1.0 && amount.sy == 1.0) {
        engine::Vec3 h = engine::Vec3::Zero(), v = engine::Vec3::Zero();
        h[projection.horizontal()] = 1.0;
        v[projection.vertical()] = 1.0;
        return engine::rotation(amount.angle, pivot, h.cross(v));  // toward the viewer
    }
    engine::Vec3 factors = engine::Vec3::Ones();
    factors[projection.horizontal()] = amount.sx;
    factors[projection.vertical()] = amount.sy;
    if (amount.sx == amount.sy)
        factors[projection.depth()] = amount.sx;
    return engine::scaling(factors, pivot);
}

QString gestureDescription(const GestureAmount& amount, Grip grip)
{
    const auto tr = [](const char* text) { return QCoreApplication::translate("TransformTool", text); };
    if (grip == Grip::Rotate)
        return tr("Rotate by %1°").arg(number(amount.angle * 180.0 / std::numbers::pi));
    if (amount.sx == amount.sy)
        return tr("Scale by %1").arg(number(amount.sx));
    return tr("Scale by %1").arg(number(amount.sx) + QStringLiteral(" × ") + number(amount.sy));
}

}  // namespace curves::view
