#pragma once
// The handles of the current curve: one marker per control point (constant screen size at any
// zoom), the two control handles of each Bézier anchor and the tangent handles of Hermite points,
// drawn as lines from their point. One item paints and hit-tests them all, so a curve of 100,000
// points costs no 100,000 items; only markers inside the exposed rectangle are drawn, and none
// while more than denseThreshold would crowd the view (zooming in brings them back). Within a run
// of points nearer each other than crowdedPixels on screen the markers are neither drawn nor
// grabbed (a black band, not handles), unless selected; a rubber band still selects them.

#include "model/document.h"
#include "model/selection.h"
#include "view/scene_coordinates.h"

#include <QGraphicsItem>

#include <optional>

namespace curves::view {

struct HandleRef {
    enum class Kind { Point, Tangent } kind = Kind::Point;
    int index = 0;
    friend bool operator==(const HandleRef&, const HandleRef&) = default;
};

class HandlesItem final : public QGraphicsItem {
public:
    // `view` (the scene's) says which plane the handles are seen in; it outlives the item.
    HandlesItem(const model::Document& document, const model::Selection& selection, const Projection& view = topView);

    enum { Type = HandlesItemType };  // what qgraphicsitem_cast compares
    [[nodiscard]] int type() const override { return Type; }
    void setCurve(model::CurveId id);
    [[nodiscard]] model::CurveId curve() const noexcept { return m_curve; }
    void refresh();                            // the whole point list changed
    void refreshPoints(int first, int last);   // points [first, last] moved: repaint only them
    void setPixelSize(double sceneUnitsPerPixel);
    void setHovered(std::optional<HandleRef> handle);

    // The handle under `scenePos`, within a few pixels; tangent knobs win over points they cover.
    [[nodiscard]] std::optional<HandleRef> handleAt(const QPointF& scenePos) const;
    // Points inside a scene rectangle (rubber band).
    [[nodiscard]] std::vector<int> pointsIn(const QRectF& sceneRect) const;
    // Where a Hermite tangent's knob sits: p + m / 3 (the matching Bézier control point), as seen.
    [[nodiscard]] static QPointF tangentKnob(const engine::Vec3& point, const engine::Vec3& tangent, const Projection& view = topView);

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    static constexpr double markerPixels = 4.5;  // half the side of a point marker
    static constexpr double hitPixels = 7.0;
    static constexpr int denseThreshold = 4000;  // more visible handles than this are not drawn
    static constexpr double crowdedPixels = hitPixels;  // nearer neighbours than this: too dense to use

    // Whether point `index`'s marker is hidden at the present pixel size: every neighbour of its
    // role (the neighbouring anchors, for a Bézier anchor or its controls) lies within
    // crowdedPixels of it, and it is not selected.
    [[nodiscard]] bool isCrowded(int index) const;

private:
    [[nodiscard]] const model::CurveData* data() const;
    // Where each handle was last drawn (scene), so a move repaints where it was and where it is.
    void cache(std::size_t first, std::size_t last);
    [[nodiscard]] QRectF markerRect(const QPointF& at) const;
    [[nodiscard]] bool crowdedAt(const model::CurveData& c, int index) const;
    std::vector<QPointF> m_points, m_knobs;  // the points and Hermite tangent knobs in the scene (no knobs for other kinds)

    const model::Document& m_document;
    const model::Selection& m_selection;
    const Projection* m_view;
    model::CurveId m_curve;
    QRectF m_bounds;
    double m_pixel = 1.0;
    std::optional<HandleRef> m_hovered;
};

}  // namespace curves::view
