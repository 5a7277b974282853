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

// The bytes of the export to `target` (its format from the extension). `source`, the project's own
// file if it has one, is never overwritten: an export to it (say a project that happens to be
// named .svg) is refused.
[[nodiscard]] std::variant<QByteArray, Error> exportedBytes(const model::Project& project, const QString& target,
                                                            const ExportOptions& options, const QString& source = {});

// Makes the export's bytes and writes them atomically.
[[nodiscard]] std::optional<Error> exportDrawing(const model::Project& project, const QString& target,
                                                 const ExportOptions& options, const QString& source = {});

// True if both paths name one existing file (the same device and inode: links and other
// spellings of a path included).
[[nodiscard]] bool isSameFile(const QString& a, const QString& b);

}  // namespace curves::io
