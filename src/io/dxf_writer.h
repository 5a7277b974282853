#pragma once
// DXF (AutoCAD R2000, ASCII) of a drawing, for CAD programs: each curve a degree-3 SPLINE entity
// carrying its exact Bézier segments (control points p0 c1 c2 p3 c1 c2 p3 ..., knots with
// multiplicity 3 at the joints and 4 at the ends), on a layer named after the curve with the
// nearest standard colour; $INSUNITS gives the units. The file structure comes from dxflib (the
// library QCAD uses); numbers are written in their shortest round-trip form.

#include "io/drawing.h"

#include <QByteArray>

namespace curves::io {

[[nodiscard]] QByteArray dxfDocument(const Drawing& drawing);

// The SPLINE knot vector for `segments` Bézier segments: 0 0 0 0 1 1 1 2 2 2 ... n n n n.
[[nodiscard]] std::vector<double> bezierKnots(std::size_t segments);

}  // namespace curves::io
