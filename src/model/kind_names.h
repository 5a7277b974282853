#pragma once
// Words for the user interface: kind and parameterization names as menus and messages show them.

#include "engine/curve_kind.h"

#include <QString>

namespace curves::model {

[[nodiscard]] QString kindDisplayName(engine::CurveKind kind);  // "Bézier", "Catmull-Rom", "B-spline"
[[nodiscard]] QString parameterizationDisplayName(engine::Parameterization p);  // "Chordal"

}  // namespace curves::model
