#pragma once
// How handles look in every view (the 2-D views' HandlesItem and the 3-D view): colours and the
// marker shapes (Bézier control points round, points on the curve square).

#include "engine/curve_spec.h"

#include <QColor>
#include <QPointF>

class QPainter;

#include <cstddef>

namespace curves::view::handle_style {

inline const QColor point(30, 30, 30);
inline const QColor lockedPoint(150, 150, 150);
inline const QColor control(90, 90, 200);
inline const QColor selected(230, 110, 0);
inline const QColor hover(0, 150, 255);

[[nodiscard]] inline bool isBezierControl(const engine::CurveSpec& spec, std::size_t i)
{
    return spec.kind == engine::CurveKind::Bezier && i % 3 != 0;
}

// The mark of a point on the curve at `centre`, `size` its half width, in the painter's pen and
// brush: a square; for a Bézier anchor its node type, as vector editors mark them: a corner a
// diamond, a smooth node a square, a symmetric one a square with a dot.
void drawPointMark(QPainter& painter, const engine::CurveSpec& spec, std::size_t i, const QPointF& centre, double size);

}  // namespace curves::view::handle_style
