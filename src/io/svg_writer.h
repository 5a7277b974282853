#pragma once
// SVG 1.1 of a drawing at true size: each curve a <path> of exact cubic Bézier commands
// (M ... C ... Z) in document units, width/height in the document's units with a matching
// viewBox, the document's y axis (up) mapped to SVG's (down), stroke colour and width from the
// curve's style, the name as id and <title>; optionally a layer with the control points and
// polygons. 3-D curves are drawn by their x and y.

#include "io/chunked_text.h"
#include "io/drawing.h"

#include <QByteArray>

namespace curves::io {

[[nodiscard]] QByteArray svgDocument(const Drawing& drawing);
// The same text into `out` as it is made (an export streams it to the file); flushed at the end.
void writeSvg(const Drawing& drawing, ChunkedText& out);

}  // namespace curves::io
