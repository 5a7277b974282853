#pragma once
// View > Compare Kinds: the current curve's points drawn under the other interpolating kinds as
// faint dashed ghosts, each labelled (engine::comparedKinds). Nothing is solved while hidden;
// curves of more than maxGhostPoints points get no ghosts (four extra solves per drag step).

#include "engine/curve_kind.h"
#include "model/document.h"
#include "view/scene_coordinates.h"

#include <QGraphicsItem>
#include <QPainterPath>

#include <vector>

namespace curves::view {

class KindGhostsItem final : public QGraphicsItem {
public:
    KindGhostsItem(const model::Document& document, const Projection& view);

    enum { Type = KindGhostsItemType };
    [[nodiscard]] int type() const override { return Type; }
    void setCurve(model::CurveId id);
    void setShown(bool shown);
    void setPixelSize(double sceneUnitsPerPixel);
    void refresh();

    struct Ghost {
        engine::CurveKind kind;
        QString label;
        QPainterPath path;  // scene
        QPointF labelAt;    // scene: a point of the ghost, where its name is written
        QColor color;
    };
    [[nodiscard]] const std::vector<Ghost>& ghosts() const noexcept { return m_ghosts; }
    static constexpr std::size_t maxGhostPoints = 2000;

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

private:
    const model::Document& m_document;
    const Projection* m_view;
    model::CurveId m_curve;
    bool m_shown = false;
    double m_pixel = 1.0;
    std::vector<Ghost> m_ghosts;
    QRectF m_bounds;
};

}  // namespace curves::view
