#pragma once
// SVG path data (the `d` attribute, SVG 1.1's grammar) as cubic Bézier subpaths in the curve
// file's layout (anchor, control, control, anchor, ...; a closed one without its last anchor):
// lines become straight cubics (controls at thirds, exact), quadratics cubics by exact degree
// elevation, elliptical arcs cubics of pieces short enough (at most 90°) to stay within `arcTolerance` of the
// ellipse. Coordinates as written (the caller applies transforms and the y flip).

#include "engine/curve_spec.h"

#include <QString>

#include <variant>
#include <vector>

namespace curves::io {

struct PathSubpath {
    std::vector<engine::Vec3> points;  // z = 0
    bool closed = false;
    bool hasArcs = false;  // approximated, not exact
};

struct PathDataError {
    qsizetype offset = 0;  // into the path data
    QString message;
    std::vector<PathSubpath> drawn;  // what the data before the error draws (SVG renders up to it)
};

[[nodiscard]] std::variant<std::vector<PathSubpath>, PathDataError> parsePathData(const QString& d, double arcTolerance);

// A list of numbers by the same grammar (comma-whitespace between, "10-5" is two): points,
// viewBox. The error's offset is into the text.
[[nodiscard]] std::variant<std::vector<double>, PathDataError> parseNumberList(const QString& text);

}  // namespace curves::io
