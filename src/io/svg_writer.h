#pragma once
// SVG 1.1 of a project at true size: each curve a <path> of exact cubic Bézier commands
// (M ... C ... Z) in document units, width/height in the document's units with a matching
// viewBox, the document's y axis (up) mapped to SVG's (down), stroke colour and width from the
// curve's style, the name as id and <title>. 3-D curves are drawn by their x and y.

#include "model/project.h"

#include <QByteArray>

namespace curves::io {

struct SvgOptions {
    bool visibleOnly = true;     // hidden curves are left out
    double margin = 0.0;         // around the drawing, in document units (added to half the widest stroke)
};

[[nodiscard]] QByteArray svgDocument(const model::Project& project, const SvgOptions& options = {});

}  // namespace curves::io
