#pragma once
// Exact input while placing points, as CAD command lines take it. In the view's plane (x, y in
// the Top view, x, z in the Front, y, z in the Right):
//   "a, b"        absolute, at depth 0        "x, y, z"   absolute, all three document axes
//   "@da, db"     a step from the last point  "@dx, dy, dz"
//   "r<angle"     polar from the origin       "@r<angle"  polar from the last point
// Angles are degrees counter-clockwise from the view's horizontal axis; values are separated by a
// comma or spaces; the decimal point is a dot. The last point keeps its depth for relative input.

#include "engine/curve_spec.h"
#include "view/scene_coordinates.h"

#include <QString>

#include <optional>

namespace curves::view {

struct ParsedCoordinates {
    std::optional<engine::Vec3> point;
    QString error;  // when there is no point: what is wrong and what is expected
};

[[nodiscard]] ParsedCoordinates parseCoordinates(const QString& text, const Projection& view, const engine::Vec3& last);

// Whether a key's text starts coordinate input (a digit, sign, point or @).
[[nodiscard]] bool startsCoordinates(const QString& keyText);

}  // namespace curves::view
