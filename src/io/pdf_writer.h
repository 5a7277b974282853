#pragma once
// PDF export written directly, not through QPdfWriter: one page of vector paths (the drawing's
// Bézier pieces as PDF's own curve operator) in a content stream deflated as it is made, so a
// drawing of a million pieces streams to its file in a fraction of a second and no second copy
// of it is ever held. Coordinates are PostScript points with three decimals (0.35 µm on paper).
// It draws what paintDrawing() paints for printing and PNG: the same placement, strokes, colours
// and control points layer.

#include "io/chunked_text.h"
#include "io/drawing.h"
#include "io/io_error.h"
#include "io/painted_drawing.h"

#include <variant>

namespace curves::io {

struct PdfPage {
    double widthPt = 0, heightPt = 0;
    Placement placement;  // in points from the page's top-left corner, y down (as paintDrawing)
};

// The page the options ask for with the drawing placed on it, or why there is none.
[[nodiscard]] std::variant<PdfPage, Error> pdfPage(const Drawing& drawing, const ExportOptions& options, const QString& target);

void writePdf(const Drawing& drawing, const PdfPage& page, ChunkedText& out);

// The whole file in memory (the export dialog's preview and size, the tests).
[[nodiscard]] std::variant<QByteArray, Error> pdfDocument(const Drawing& drawing, const ExportOptions& options,
                                                          const QString& target);

}  // namespace curves::io
