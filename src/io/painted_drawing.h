#pragma once
// The drawing through QPainter: PNG and printing paint with paintDrawing(), so they agree (the
// PDF export, io/pdf_writer, writes the same drawing itself). Device coordinates put the
// drawing's top-left corner (minX, maxY) at `origin`, with `scale` device units per document
// unit and y pointing down.

#include "io/drawing.h"
#include "io/io_error.h"

#include <QByteArray>
#include <QPointF>

#include <variant>

class QPainter;

namespace curves::io {

struct Placement {
    double scale = 1.0;  // device units per document unit
    QPointF origin;      // where the drawing's top-left corner lands
};

// `minStroke` (device units) keeps hairlines visible on raster devices.
void paintDrawing(QPainter& painter, const Drawing& drawing, const Placement& placement, double minStroke = 0.0);

// The placement inside `area` (device units): true size at `dotsPerMm`, centred, or fitted.
[[nodiscard]] Placement placeOnPage(const Drawing& drawing, const QRectF& area, double dotsPerMm, bool fitToPage);

[[nodiscard]] std::variant<QByteArray, Error> pngImage(const Drawing& drawing, const ExportOptions& options,
                                                       const QString& target);

inline constexpr qint64 maxRasterPixels = 200'000'000;

}  // namespace curves::io
