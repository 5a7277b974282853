#pragma once
#include "engine/curve_spec.h"

#include <string>
#include <vector>

namespace curves::engine {

// View > Compare Kinds: the points a curve passes through or is shaped by (an interpolating
// kind's points, a Bézier curve's anchors, a B-spline's control points) under each other
// interpolating kind, so the chapter's contrasts show at a glance: the global natural spline
// against the local Catmull-Rom and cardinal (tension 0.5) ones, and the single polynomial's
// overshoot where the points are a graph. Specs that would not solve are left out.
struct KindGhost {
    CurveKind kind;
    std::string label;  // "natural, chordal", "Catmull-Rom, centripetal", "cardinal, tension 0.5", "polynomial"
    CurveSpec spec;
};
[[nodiscard]] std::vector<KindGhost> comparedKinds(const CurveSpec& spec);

// The points through which comparedKinds() draws.
[[nodiscard]] std::vector<Vec3> shapingPoints(const CurveSpec& spec);

}  // namespace curves::engine
