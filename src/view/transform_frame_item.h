#pragma once
// The Transform tool's frame on the canvas: the selection's box, dashed, with a square grip at
// each corner and side (scale) and a round knob on a stalk above it (rotate); while a grip is
// dragged, the transformed curves drawn faint over the originals and the amount written by the
// cursor. Sizes in pixels at every zoom.

#include "view/scene_coordinates.h"
#include "view/transform_gesture.h"

#include <QGraphicsItem>
#include <QPainterPath>

#include <optional>

namespace curves::view {

class TransformFrameItem final : public QGraphicsItem {
public:
    TransformFrameItem();

    enum { Type = TransformFrameItemType };
    [[nodiscard]] int type() const override { return Type; }

    void setFrame(std::optional<QRectF> frame);  // scene coordinates; nothing hides the item
    [[nodiscard]] const std::optional<QRectF>& frame() const noexcept { return m_frame; }
    // The drag's picture: the transformed shapes and the amount written at `at`.
    void setPreview(QPainterPath shapes, QString label, const QPointF& at);
    void clearPreview();
    [[nodiscard]] const QString& label() const noexcept { return m_label; }
    void setHotGrip(Grip grip);
    void setPixelSize(double sceneUnitsPerPixel);

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    std::optional<QRectF> m_frame;
    QPainterPath m_preview;
    QString m_label;
    QPointF m_labelAt;
    Grip m_hot = Grip::None;
    double m_pixel = 1.0;
};

}  // namespace curves::view
