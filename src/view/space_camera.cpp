#include "view/space_camera.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace curves::view {

using engine::Vec3;

void SpaceCamera::setView(engine::StandardView view)
{
    using std::numbers::pi;
    switch (view) {
    case engine::StandardView::Top: azimuth = 0.0, elevation = pi / 2; break;
    case engine::StandardView::Front: azimuth = 0.0, elevation = 0.0; break;
    case engine::StandardView::Right: azimuth = pi / 2, elevation = 0.0; break;
    case engine::StandardView::Iso: azimuth = pi / 4, elevation = std::atan(1.0 / std::sqrt(2.0)); break;
    }
}

std::optional<QPointF> SpaceCamera::toScreen(const Vec3& p, const engine::ViewOrientation& o) const
{
    const Vec3 v = o.apply(p - target);
    double scale = zoom;
    if (perspective) {
        const double ahead = distance - v.z();  // how far in front of the eye
        if (!(ahead > distance * 1e-3))
            return std::nullopt;
        scale *= distance / ahead;
    }
    return centre() + QPointF(v.x(), -v.y()) * scale;
}

double SpaceCamera::scaleAt(const Vec3& p) const
{
    if (!perspective)
        return zoom;
    const double ahead = distance - orientation().apply(p - target).z();
    return zoom * distance / std::max(ahead, distance * 1e-3);
}

Vec3 SpaceCamera::movedOnScreen(const Vec3& p, const QPointF& screenDelta) const
{
    const double s = scaleAt(p);
    return p + orientation().unapply(Vec3(screenDelta.x() / s, -screenDelta.y() / s, 0.0));
}

SpaceCamera::Ray SpaceCamera::rayThrough(const QPointF& screen) const
{
    const engine::ViewOrientation o = orientation();
    const QPointF d = (screen - centre()) / zoom;
    const Vec3 onTargetPlane = target + o.unapply(Vec3(d.x(), -d.y(), 0.0));
    if (!perspective)
        return {onTargetPlane, -o.toward()};
    const Vec3 eye = target + o.toward() * distance;
    return {eye, (onTargetPlane - eye).normalized()};
}

void SpaceCamera::orbit(const QPointF& screenDelta)
{
    using std::numbers::pi;
    azimuth = std::remainder(azimuth - screenDelta.x() * radiansPerPixel, 2 * pi);
    elevation = std::clamp(elevation + screenDelta.y() * radiansPerPixel, -pi / 2, pi / 2);
}

void SpaceCamera::pan(const QPointF& screenDelta)
{
    target -= orientation().unapply(Vec3(screenDelta.x() / zoom, -screenDelta.y() / zoom, 0.0));
}

void SpaceCamera::zoomAt(const QPointF& screen, double factor)
{
    const double next = std::clamp(zoom * factor, minZoom, maxZoom);
    const QPointF d = screen - centre();
    // the target plane's point under the cursor stays there: target moves by d/zoom - d/next
    const QPointF shift = d / zoom - d / next;
    target += orientation().unapply(Vec3(shift.x(), -shift.y(), 0.0));
    zoom = next;
}

void SpaceCamera::fit(const engine::Box& box)
{
    // nothing, or a single point: the 100 x 100 square about it in z = 0 (as the 2-D views show)
    const Vec3 centre = box.isEmpty() ? Vec3::Zero() : Vec3((box.min + box.max) / 2.0);
    const bool degenerate = box.isEmpty() || !((box.max - box.min).norm() > 1e-9);
    const engine::Box b = degenerate ? engine::Box{centre - Vec3(50, 50, 0), centre + Vec3(50, 50, 0)} : box;
    target = (b.min + b.max) / 2.0;
    const double radius = (b.max - b.min).norm() / 2.0;
    const double side = std::max(std::min(viewport.width(), viewport.height()), 1.0);
    zoom = std::clamp(0.45 * side / radius, minZoom, maxZoom);
    distance = 4.0 * radius;  // the eye stays outside the drawing's sphere, with a moderate field of view
}

}  // namespace curves::view
