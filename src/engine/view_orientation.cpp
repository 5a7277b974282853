#include "engine/view_orientation.h"

#include <Eigen/Geometry>

#include <cmath>

namespace curves::engine {

std::string_view standardViewName(StandardView view)
{
    switch (view) {
    case StandardView::Top: return "top";
    case StandardView::Front: return "front";
    case StandardView::Right: return "right";
    case StandardView::Iso: return "iso";
    }
    return "top";
}

std::optional<StandardView> standardViewNamed(std::string_view name)
{
    for (StandardView v : allStandardViews)
        if (standardViewName(v) == name)
            return v;
    return std::nullopt;
}

ViewOrientation ViewOrientation::fromAngles(double azimuth, double elevation)
{
    const Vec3 right(std::cos(azimuth), std::sin(azimuth), 0.0);
    const Vec3 toward(std::sin(azimuth) * std::cos(elevation), -std::cos(azimuth) * std::cos(elevation), std::sin(elevation));
    ViewOrientation o;
    o.rows.row(0) = right.transpose();
    o.rows.row(1) = toward.cross(right).normalized().transpose();
    o.rows.row(2) = toward.transpose();
    return o;
}

ViewOrientation ViewOrientation::lookingFrom(const Vec3& toward)
{
    if (!(toward.squaredNorm() > 0.0) || !toward.allFinite())
        return {};
    // 0.0 - y, not -y: a direction straight down or up has y = +0, and atan2(0, -0) would be pi
    const double azimuth = std::atan2(toward.x(), 0.0 - toward.y());
    const double elevation = std::atan2(toward.z(), std::hypot(toward.x(), toward.y()));
    return fromAngles(azimuth, elevation);
}

ViewOrientation standardOrientation(StandardView view)
{
    ViewOrientation o;
    switch (view) {
    case StandardView::Top: break;
    case StandardView::Front: o.rows << 1, 0, 0, 0, 0, 1, 0, -1, 0; break;
    case StandardView::Right: o.rows << 0, 1, 0, 0, 0, 1, 1, 0, 0; break;
    case StandardView::Iso: {
        // exact rows, not fromAngles(pi/4, atan(1/sqrt 2)): the matrix docs/views.md states
        const double r2 = std::sqrt(2.0), r3 = std::sqrt(3.0), r6 = std::sqrt(6.0);
        o.rows << 1 / r2, 1 / r2, 0, -1 / r6, 1 / r6, 2 / r6, 1 / r3, -1 / r3, 1 / r3;
        break;
    }
    }
    return o;
}

std::vector<CubicBezier> viewed(std::span<const CubicBezier> pieces, const ViewOrientation& view)
{
    std::vector<CubicBezier> out;
    out.reserve(pieces.size());
    for (const CubicBezier& z : pieces)
        out.push_back(view.apply(z));
    return out;
}

std::vector<Vec3> viewed(std::span<const Vec3> points, const ViewOrientation& view)
{
    std::vector<Vec3> out;
    out.reserve(points.size());
    for (const Vec3& p : points)
        out.push_back(view.apply(p));
    return out;
}

}  // namespace curves::engine
