#pragma once
// The Transform tool's frame and the map a drag of one of its grips makes, as in vector editors:
// a corner grip scales uniformly about the opposite corner (Shift: about the centre), a side grip
// stretches along one axis, the knob above the frame rotates about the centre (Ctrl: in steps of
// 15°). Pure geometry in the scene's coordinates and the view's projection.

#include "engine/affine_map.h"
#include "view/scene_coordinates.h"

#include <QPointF>
#include <QRectF>
#include <QString>

#include <optional>

namespace curves::view {

enum class Grip { None, Rotate, TopLeft, TopRight, BottomRight, BottomLeft, Top, Right, Bottom, Left };

// How far above the frame the rotation knob sits, and how near a grip a press must be, in pixels.
inline constexpr double rotateKnobPixels = 28.0, gripPixels = 6.0;

[[nodiscard]] QPointF gripPosition(const QRectF& frame, Grip grip, double pixel);
[[nodiscard]] Grip gripAt(const QRectF& frame, const QPointF& pos, double pixel);
[[nodiscard]] bool isScaleGrip(Grip grip) noexcept;

// What a gesture does: a turn (radians, counter-clockwise as the view shows it) or scale factors
// along the view's horizontal and vertical axes, about `pivot` (scene coordinates).
struct GestureAmount {
    double angle = 0.0;
    double sx = 1.0, sy = 1.0;
    QPointF pivot;
};

// The amount a drag of `grip` from `press` to `now` makes; `fine` snaps the angle to 15°,
// `aboutCentre` scales about the frame's centre. Nothing when it is degenerate (a zero scale).
[[nodiscard]] std::optional<GestureAmount> dragAmount(const QRectF& frame, Grip grip, const QPointF& press, const QPointF& now,
                                                      bool fine, bool aboutCentre);
// The amount a typed value makes: degrees for the knob, a factor for a scale grip.
[[nodiscard]] std::optional<GestureAmount> typedAmount(const QRectF& frame, Grip grip, double value, bool aboutCentre);

// The document map of an amount seen in `projection`'s plane (a uniform scale scales the depth
// too, so it stays a similarity); `depth` is the pivot's depth coordinate.
[[nodiscard]] engine::AffineMap gestureMap(const GestureAmount& amount, const Projection& projection, double depth);
// "Rotate by 30°", "Scale by 1.5", "Scale by 1.5 × 1" (horizontal × vertical).
[[nodiscard]] QString gestureDescription(const GestureAmount& amount, Grip grip);

}  // namespace curves::view
