#pragma once
// Where the drawing is: the box of every visible curve's Bézier control points and its points
// (it holds the curves, by the convex hull property, and costs no root finding). Views fit it.

#include "engine/analysis.h"
#include "model/document.h"
#include "model/selection.h"

namespace curves::model {

[[nodiscard]] engine::Box visibleDrawingBox(const Document& document);
// The tight box of what a shape command acts on: the points, or the solved curves (an unsolved
// one by its points), as Transform's centre and its tool's frame take it.
[[nodiscard]] engine::Box shapeTargetBox(const Document& document, const Selection::ShapeTarget& target);

}  // namespace curves::model
