#pragma once
// DXF drawings (ASCII, R12 to R2018, read with dxflib) as curves: SPLINE (non-rational degree 1
// to 3 exact as Bézier curves, rational and higher degrees within 1e-9 of the drawing's size,
// fit-point-only splines as natural cubic splines through their points), LWPOLYLINE and POLYLINE
// (bulges become arcs, 3-D polylines keep z), LINE, ARC, CIRCLE, ELLIPSE, and blocks placed by
// INSERT (scaled, turned, in arrays). Entities in an object coordinate system (extrusion) are
// placed in space by the DXF's arbitrary axis algorithm. $INSUNITS sets the units; curves are
// named by their layer (one per entity); colours come from the true colour (420), the colour
// index or the layer's, widths from the lineweight (370); layers that are off or frozen arrive
// hidden, locked ones locked. What draws no curve (text, dimensions, hatches) is counted in the
// report by entity type.

#include "io/import_report.h"
#include "io/io_error.h"

#include <QByteArray>

#include <optional>
#include <variant>

namespace curves::io {

struct DxfReadOptions {
    std::optional<model::Units> units;  // the coordinates' units; by default the file's ($INSUNITS)
    qint64 pointLimit = 10'000'000;     // the project loader's
    qint64 entityLimit = 2'000'000;     // entities drawn, each insert of a block counted again
};

inline constexpr qint64 maxDxfFileBytes = 256LL * 1024 * 1024;

// An error (not a note) only when nothing can be read: not an ASCII DXF, over a limit.
[[nodiscard]] std::variant<ImportedDrawing, Error> readDxf(const QByteArray& data, const QString& source,
                                                           const DxfReadOptions& options = {});
[[nodiscard]] std::variant<ImportedDrawing, Error> importDxfFile(const QString& path, const DxfReadOptions& options = {});

// The colour of an AutoCAD colour index 1..255 (7, white on black, is black on paper).
[[nodiscard]] QColor aciColor(int index);

}  // namespace curves::io
