#pragma once
// Object snapping, as CAD programs do it: near the cursor, the points of every visible curve
// (an open curve's ends named as such), intersections of two curves, the arc-length midpoint of
// each segment, and the nearest point of a curve, in that order of preference. Seen in the view's
// plane; curves of more than maxSnapPoints points are left out (a million points per mouse move
// is issue 14's business).

#include "model/document.h"
#include "view/scene_coordinates.h"

#include <optional>
#include <vector>

namespace curves::view {

struct SnapTarget {
    enum class Kind { End, Point, Intersection, Middle, Nearest };
    Kind kind = Kind::Point;
    QPointF scene;
    engine::Vec3 point = engine::Vec3::Zero();  // the document point it stands for (with its depth)
};

// What a drag must not snap to: the points being moved, and the geometry of their curve.
struct SnapExclusion {
    model::CurveId curve;
    std::vector<int> points;
};

inline constexpr std::size_t maxSnapPoints = 20000;

[[nodiscard]] std::optional<SnapTarget> findObjectSnap(const model::Document& document, const Projection& view,
                                                       const QPointF& at, double radius, const SnapExclusion& exclusion = {});

[[nodiscard]] QString snapKindName(SnapTarget::Kind kind);  // "end", "point", "intersection", "midpoint", "nearest"

}  // namespace curves::view
