#pragma once
// SVG documents (SVG 1.1, with what Inkscape writes) as Bézier curves: every path, line,
// polyline, polygon, rect (rounded too), circle and ellipse, through nested groups and
// <svg>s with their transforms and viewBoxes and through <use> of elements and symbols.
// Lines, quadratics and cubics arrive exact; elliptical arcs as cubics within 1e-9 of the
// drawing's size (said in the report). Sizes come from the root's width, height and viewBox, so
// a 100 mm line drawn in Inkscape arrives 100 mm long; y is flipped about the user origin
// (SVG's y points down, the drawing's up), so our own exports read back to the same numbers.
// Stroke colour and width come along (a fill colour where there is no stroke); hidden elements
// arrive hidden, Inkscape's locked ones locked, its node types (sodipodi:nodetypes) kept.
// Text, images and what else draws no curve are listed in the report, never dropped unsaid.

#include "io/import_report.h"
#include "io/io_error.h"

#include <QByteArray>

#include <optional>
#include <variant>

namespace curves::io {

struct SvgReadOptions {
    std::optional<model::Units> units;  // the coordinates' units; by default the file's own (its width's)
    qint64 pointLimit = 10'000'000;     // the project loader's
    qint64 instanceLimit = 2'000'000;   // elements drawn, each use counted again (against use bombs)
};

inline constexpr qint64 maxSvgFileBytes = 256LL * 1024 * 1024;

// An error (not a note) only when nothing can be read: not XML, not SVG, over a limit.
[[nodiscard]] std::variant<ImportedDrawing, Error> readSvg(const QByteArray& data, const QString& source,
                                                           const SvgReadOptions& options = {});
[[nodiscard]] std::variant<ImportedDrawing, Error> importSvgFile(const QString& path, const SvgReadOptions& options = {});

}  // namespace curves::io
