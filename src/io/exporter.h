#pragma once
// One entry point for every export: the format from the target's extension (svg, pdf, png, dxf),
// the file written atomically (an error leaves no partial file and keeps an older one).

#include "io/drawing.h"
#include "io/io_error.h"

#include <optional>

namespace curves::io {

enum class ExportFormat { Svg, Pdf, Png, Dxf };

[[nodiscard]] std::optional<ExportFormat> exportFormatFor(const QString& path);
[[nodiscard]] QString formatSuffix(ExportFormat format);  // "svg"

// PDF and PNG need a QGuiApplication (fonts, painting); SVG and DXF are text.
[[nodiscard]] bool needsGui(ExportFormat format);

// The bytes of the drawing in a format, or why it cannot be made.
[[nodiscard]] std::variant<QByteArray, Error> exportBytes(const Drawing& drawing, ExportFormat format,
                                                          const ExportOptions& options, const QString& target);

[[nodiscard]] std::optional<Error> exportDrawing(const model::Project& project, const QString& target,
                                                 const ExportOptions& options);

}  // namespace curves::io
