#pragma once
// View > Continuity at Joints: a ring around every joint of the current curve, coloured by how
// its segments meet there (green G2, yellow G1, red G0: a kink), as engine::joints() measures
// it. The rings have a fixed size in pixels, around the point markers; nothing is computed
// while they are hidden.

#include "engine/continuity.h"
#include "model/document.h"
#include "view/scene_coordinates.h"

#include <QGraphicsItem>

#include <vector>

namespace curves::view {

class JointMarksItem final : public QGraphicsItem {
public:
    // `view` says which plane the marks are seen in; it outlives the item.
    JointMarksItem(const model::Document& document, const Projection& view);

    enum { Type = JointMarksItemType };
    [[nodiscard]] int type() const override { return Type; }
    void setCurve(model::CurveId id);
    void setShown(bool shown);
    void setPixelSize(double sceneUnitsPerPixel);
    void refresh();  // the curve's geometry changed (or the plane): measure again

    struct Mark {
        QPointF at;  // scene
        engine::Joint::Level level;
    };
    [[nodiscard]] const std::vector<Mark>& marks() const noexcept { return m_marks; }
    [[nodiscard]] static QColor colorOf(engine::Joint::Level level);

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    static constexpr double markPixels = 8.0;  // the ring's radius: around a point's marker

private:
    void updateBounds();

    const model::Document& m_document;
    const Projection* m_view;
    model::CurveId m_curve;
    bool m_shown = false;
    double m_pixel = 1.0;
    std::vector<Mark> m_marks;
    QRectF m_bounds;
};

}  // namespace curves::view
