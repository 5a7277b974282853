#pragma once
// The geometry of SVG's basic shapes and paths in their own user space, as Bézier subpaths:
// path (its d), line, polyline, polygon, rect (rounded corners by rx, ry), circle and ellipse.
// Shapes go through the path data reader, so a circle is four arcs there as in SVG 2's rules.

#include "io/svg_path.h"

#include <QXmlStreamAttributes>

namespace curves::io::svg {

[[nodiscard]] bool isShape(const QString& element);

struct ShapeGeometry {
    std::vector<PathSubpath> subpaths;  // none for a shape that draws nothing (a rect of width 0)
    QString error;                      // what is wrong, when something is; the subpaths are then what is drawn up to it
};
[[nodiscard]] ShapeGeometry shapeGeometry(const QString& element, const QXmlStreamAttributes& attributes, double arcTolerance);

}  // namespace curves::io::svg
