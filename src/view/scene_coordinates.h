#pragma once
// Document coordinates have their vertical axis up; the scene has y down. Every conversion goes
// through a Projection: the view plane of the canvas, one of the three orthographic views of CAD
// programs. A cubic Bézier seen in a plane is the Bézier of its seen control points, so every view
// draws the curves exactly. Edits in a view change the two coordinates it shows and keep the
// third (the depth) of the point being moved.

#include "engine/analysis.h"

#include <QColor>
#include <QPointF>
#include <QRectF>
#include <QString>

namespace curves::view {

// Top: looking down -z, x right and y up. Front: looking along +y, x right and z up. Right:
// looking along -x, y right and z up.
enum class Plane { Top, Front, Right };

struct Projection {
    Plane plane = Plane::Top;

    [[nodiscard]] constexpr int horizontal() const noexcept { return plane == Plane::Right ? 1 : 0; }
    [[nodiscard]] constexpr int vertical() const noexcept { return plane == Plane::Top ? 1 : 2; }
    [[nodiscard]] constexpr int depth() const noexcept { return plane == Plane::Top ? 2 : plane == Plane::Front ? 1 : 0; }

    [[nodiscard]] QPointF toScene(const engine::Vec3& p) const { return {p[horizontal()], -p[vertical()]}; }
    // A direction (a normal, an offset) in the scene: only the vertical flips.
    [[nodiscard]] QPointF sceneVector(const engine::Vec3& v) const { return {v[horizontal()], -v[vertical()]}; }
    // The document point at scene position q, with the depth of `keep` (the point being moved).
    [[nodiscard]] engine::Vec3 fromScene(const QPointF& q, const engine::Vec3& keep = engine::Vec3::Zero()) const
    {
        engine::Vec3 p = keep;
        p[horizontal()] = q.x();
        p[vertical()] = -q.y();
        return p;
    }
    // A document box as seen, as a scene rectangle (empty box: a null rectangle).
    [[nodiscard]] QRectF sceneRect(const engine::Box& box) const
    {
        if (box.isEmpty())
            return {};
        return QRectF(QPointF(box.min[horizontal()], -box.max[vertical()]), QPointF(box.max[horizontal()], -box.min[vertical()]));
    }
    // "x", "y" or "z": the axis names the view shows.
    [[nodiscard]] static QString axisName(int axis) { return QString(QLatin1Char(char('x' + axis))); }

    friend bool operator==(const Projection&, const Projection&) = default;
};

[[nodiscard]] QString planeName(Plane plane);  // "Top", "Front", "Right"
inline constexpr Projection topView{};
inline const QColor activePaneColor(60, 130, 220);  // the frame of the active one of Four Views

enum ItemType { CurvePathItemType = 65536 + 1, HandlesItemType, JointMarksItemType, KindGhostsItemType, MeasureItemType, SnapMarkItemType,
               TransformFrameItemType, CurveLayerType };

}  // namespace curves::view
