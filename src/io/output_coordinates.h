#pragma once
// Documents have y up; SVG and painted pages (PDF, PNG, print) have y down. Every flip of an
// output goes through here (the canvas has its own, view/scene_coordinates.h).

#include "engine/curve_spec.h"

#include <QPointF>

namespace curves::io {

// SVG user units are the document's units with y negated; the viewBox places the drawing.
[[nodiscard]] inline double svgY(double documentY)
{
    return -documentY;
}

// A page or image: `scale` device units per document unit, with the drawing's top-left corner
// (minX, maxY) at `origin`.
[[nodiscard]] inline QPointF onPage(const engine::Vec3& v, double minX, double maxY, const QPointF& origin, double scale)
{
    return origin + QPointF(v.x() - minX, maxY - v.y()) * scale;
}

}  // namespace curves::io
