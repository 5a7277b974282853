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
};

[[nodiscard]] std::variant<std::vector<PathSubpath>, PathDataError> parsePathData(const QString& d, double arcTolerance);

}  // namespace curves::io
