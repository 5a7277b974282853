#pragma once
// Where the drawing is: the box of every visible curve's Bézier control points and its points
// (it holds the curves, by the convex hull property, and costs no root finding). Views fit it.

#include "engine/analysis.h"
#include "model/document.h"

namespace curves::model {

[[nodiscard]] engine::Box visibleDrawingBox(const Document& document);

}  // namespace curves::model
