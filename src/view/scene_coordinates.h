#pragma once
// Document coordinates have y up; the scene has y down. Every conversion goes through here.
// 3-D curves are shown from above: x and y, with z kept by every edit.

#include "engine/curve_spec.h"

#include <QPointF>

namespace curves::view {

[[nodiscard]] inline QPointF toScene(const engine::Vec3& p)
{
    return {p.x(), -p.y()};
}

// The document point at scene position q, keeping `z` (the z of the point being moved).
[[nodiscard]] inline engine::Vec3 fromScene(const QPointF& q, double z = 0.0)
{
    return {q.x(), -q.y(), z};
}

enum ItemType { CurvePathItemType = 65536 + 1, HandlesItemType };

}  // namespace curves::view
