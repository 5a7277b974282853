#pragma once
// The Measure tool's read-out on the canvas: the line between the two picked positions with its
// length and angle written beside it, the arc of the curve between them when both lie on one
// curve, and the osculating circle with its radius at the first place when that is on a curve.
// It stays until the next measurement; the numbers come from the scene (CurveScene::Measurement).

#include "view/scene_coordinates.h"

#include <QGraphicsItem>
#include <QPainterPath>
#include <QStringList>

namespace curves::view {

class MeasureItem final : public QGraphicsItem {
public:
    MeasureItem();

    enum { Type = MeasureItemType };
    [[nodiscard]] int type() const override { return Type; }

    struct Readout {
        QPointF from, to;       // scene
        bool complete = false;  // false: the line follows the cursor
        QPainterPath arc;       // along the curve between them (scene), or empty
        QPainterPath circle;    // the osculating circle at `from` (scene), or empty
        QStringList lines;      // the read-out, written at the line's middle
    };
    void setReadout(Readout shape);
    void clear();
    [[nodiscard]] const Readout& readout() const noexcept { return m_readout; }
    void setPixelSize(double sceneUnitsPerPixel);

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    Readout m_readout;
    double m_pixel = 1.0;
};

}  // namespace curves::view
