#pragma once
// How a 3-D drawing is seen: an orthonormal frame whose rows are the screen's right, its up and
// the direction toward the viewer. An orthographic view maps a point p to (right·p, up·p) with
// depth toward·p; the map is linear, so the view of a cubic Bézier is the Bézier of its viewed
// control points, and every drawing of a view stays exact. The standard views are those of CAD
// programs: Top looks down -z (x right, y up), Front looks along +y (x right, z up), Right looks
// along -x (y right, z up), and Iso is the south-east isometric, seen from (1, -1, 1).

#include "engine/bezier.h"

#include <Eigen/Core>

#include <optional>
#include <span>
#include <string_view>
#include <vector>

namespace curves::engine {

enum class StandardView { Top, Front, Right, Iso };
inline constexpr StandardView allStandardViews[] = {StandardView::Top, StandardView::Front, StandardView::Right,
                                                    StandardView::Iso};
[[nodiscard]] std::string_view standardViewName(StandardView view);  // "top", "front", "right", "iso"
[[nodiscard]] std::optional<StandardView> standardViewNamed(std::string_view name);

struct ViewOrientation {
    Eigen::Matrix3d rows = Eigen::Matrix3d::Identity();  // right, up, toward the viewer

    [[nodiscard]] Vec3 right() const { return rows.row(0).transpose(); }
    [[nodiscard]] Vec3 up() const { return rows.row(1).transpose(); }
    [[nodiscard]] Vec3 toward() const { return rows.row(2).transpose(); }
    // (horizontal, vertical, depth) of p: the view's coordinates, depth growing toward the viewer.
    [[nodiscard]] Vec3 apply(const Vec3& p) const { return rows * p; }
    [[nodiscard]] CubicBezier apply(const CubicBezier& z) const { return {apply(z.p0), apply(z.c1), apply(z.c2), apply(z.p3)}; }
    // The document point whose view coordinates are v (the frame is orthonormal: its inverse is
    // its transpose).
    [[nodiscard]] Vec3 unapply(const Vec3& v) const { return rows.transpose() * v; }

    // Seen from azimuth and elevation (radians), world z upright on screen: azimuth 0 looks along
    // +y (the Front view) and grows counterclockwise seen from above (pi/2: the Right view);
    // elevation pi/2 looks straight down (the Top view). The screen's right is always horizontal
    // (cos azimuth, sin azimuth, 0), so an orbit passes over the poles without a jump.
    [[nodiscard]] static ViewOrientation fromAngles(double azimuth, double elevation);
    // Seen from the direction `toward` (a non-zero vector pointing at the viewer; zero: the Top
    // view), as fromAngles with its azimuth and elevation.
    [[nodiscard]] static ViewOrientation lookingFrom(const Vec3& toward);
};

[[nodiscard]] ViewOrientation standardOrientation(StandardView view);

// Every piece and point in view coordinates.
[[nodiscard]] std::vector<CubicBezier> viewed(std::span<const CubicBezier> pieces, const ViewOrientation& view);
[[nodiscard]] std::vector<Vec3> viewed(std::span<const Vec3> points, const ViewOrientation& view);

}  // namespace curves::engine
