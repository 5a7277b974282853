#pragma once
// Document coordinates have y up; the scene has y down. Every conversion goes through here.
// 3-D curves are shown from above: x and y, with z kept by every edit.

#include "engine/analysis.h"

#include <QPointF>
#include <QRectF>

namespace curves::view {

[[nodiscard]] inline QPointF toScene(const engine::Vec3& p)
{
    return {p.x(), -p.y()};
}

// A direction (a normal, an offset) in the scene: only y flips.
[[nodiscard]] inline QPointF sceneVector(const engine::Vec3& v)
{
    return {v.x(), -v.y()};
}

// The document point at scene position q, keeping `z` (the z of the point being moved).
[[nodiscard]] inline engine::Vec3 fromScene(const QPointF& q, double z = 0.0)
{
    return {q.x(), -q.y(), z};
}

// A document box seen from above, as a scene rectangle (empty box: a null rectangle).
[[nodiscard]] inline QRectF sceneRect(const engine::Box& box)
{
    if (box.isEmpty())
        return {};
    return QRectF(toScene(engine::Vec3(box.min.x(), box.max.y(), 0.0)), toScene(engine::Vec3(box.max.x(), box.min.y(), 0.0)));
}

enum ItemType { CurvePathItemType = 65536 + 1, HandlesItemType };

}  // namespace curves::view
