#pragma once
// DXF (AutoCAD R2000, ASCII) of a drawing, for CAD programs: each curve on a layer named after it,
// as degree-3 SPLINE entities carrying its exact Bézier segments (one per piece, or one per curve
// with knots of multiplicity 3 at the joints and 4 at the ends), or as a polyline within a
// tolerance (LWPOLYLINE, a 3-D POLYLINE for space curves). Each entity has the curve's true colour
// (group 420) beside the nearest standard one (62) and its width as the nearest standard
// lineweight (370); $INSUNITS gives the units, px drawings written in millimetres (96 px to the
// inch). The file structure comes from dxflib (the library QCAD uses); numbers are written in
// their shortest round-trip form.

#include "io/chunked_text.h"
#include "io/drawing.h"

#include <QByteArray>

namespace curves::io {

[[nodiscard]] QByteArray dxfDocument(const Drawing& drawing, const ExportOptions& options = {});
// The same text into `out` as it is made (an export streams it to the file); flushed at the end.
void writeDxf(const Drawing& drawing, const ExportOptions& options, ChunkedText& out);

// The standard lineweight (hundredths of a millimetre: 0, 5, 9, ... 211) nearest to a width in mm.
[[nodiscard]] int nearestLineweight(double millimetres);

// The SPLINE knot vector for `segments` Bézier segments: 0 0 0 0 1 1 1 2 2 2 ... n n n n.
[[nodiscard]] std::vector<double> bezierKnots(std::size_t segments);

}  // namespace curves::io
