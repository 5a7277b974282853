#pragma once
// The 3-D view's camera: it looks at `target` from azimuth and elevation (engine::ViewOrientation),
// orthographic by default, in perspective on request. Zoom is pixels per document unit in the
// plane through the target facing the viewer (so switching projections keeps that plane's size);
// in perspective the eye stands `distance` in front of the target. Orbit, pan and zoom change the
// camera only, never the document.

#include "engine/analysis.h"
#include "engine/view_orientation.h"

#include <QPointF>
#include <QSizeF>

#include <optional>

namespace curves::view {

struct SpaceCamera {
    double azimuth = 0.0, elevation = 0.0;  // radians, as engine::ViewOrientation::fromAngles
    engine::Vec3 target = engine::Vec3::Zero();
    double zoom = 4.0;  // pixels per document unit at the target's depth
    bool perspective = false;
    double distance = 100.0;  // perspective: eye to target, document units
    QSizeF viewport{400, 300};

    [[nodiscard]] engine::ViewOrientation orientation() const { return engine::ViewOrientation::fromAngles(azimuth, elevation); }
    void setView(engine::StandardView view);  // the standard view's angles, target and zoom kept

    // Where p appears on screen, or nothing when it is at or behind the eye (perspective only).
    [[nodiscard]] std::optional<QPointF> toScreen(const engine::Vec3& p) const { return toScreen(p, orientation()); }
    [[nodiscard]] std::optional<QPointF> toScreen(const engine::Vec3& p, const engine::ViewOrientation& o) const;
    // Pixels per document unit at p's depth (zoom in orthographic).
    [[nodiscard]] double scaleAt(const engine::Vec3& p) const;
    // p moved in the plane through it that faces the viewer, so that it appears `screenDelta`
    // further on (exact in both projections: that plane is seen without distortion).
    [[nodiscard]] engine::Vec3 movedOnScreen(const engine::Vec3& p, const QPointF& screenDelta) const;
    // The line of sight through a screen position: a point on it and its direction (away from
    // the viewer, unit length).
    struct Ray {
        engine::Vec3 origin, direction;
    };
    [[nodiscard]] Ray rayThrough(const QPointF& screen) const;

    void orbit(const QPointF& screenDelta);  // dragging right turns the drawing right, dragging down tilts its top toward the viewer
    void pan(const QPointF& screenDelta);    // the drawing follows the cursor
    void zoomAt(const QPointF& screen, double factor);  // the point under the cursor (target depth) stays put
    // The box fills the viewport's smaller side (with a margin); an empty box or a single point:
    // the 100 x 100 square about it in z = 0, as the 2-D views show an empty drawing.
    void fit(const engine::Box& box);

    static constexpr double radiansPerPixel = 0.008;
    static constexpr double minZoom = 1e-9, maxZoom = 1e9;

private:
    [[nodiscard]] QPointF centre() const { return {viewport.width() / 2.0, viewport.height() / 2.0}; }
};

}  // namespace curves::view
