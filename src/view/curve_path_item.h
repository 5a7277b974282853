#pragma once
// One curve on the canvas: the path built from the engine's exact Bézier pieces (cubicTo, never a
// polyline), optionally its control polygon and curvature comb. A curve that cannot be solved is
// drawn as a dashed red control polygon. The path is kept in chunks of segments, so a local edit
// rebuilds only the chunks it touched and paint() draws only the chunks it is asked to.
// paint() only paints: every geometry computation happens in refresh().

#include "model/document.h"
#include "view/scene_coordinates.h"

#include <QGraphicsItem>
#include <QPainterPath>

namespace curves::view {

class CurvePathItem final : public QGraphicsItem {
public:
    CurvePathItem(const model::Document& document, model::CurveId id);

    [[nodiscard]] model::CurveId curveId() const noexcept { return m_id; }
    [[nodiscard]] int type() const override { return CurvePathItemType; }

    // Segments [first, first + count) changed (count < 0: everything, the point list included).
    void refresh(int firstSegment = 0, int count = -1);
    void refreshControlPolygon();
    void setShowControlPolygon(bool show);
    void setShowComb(bool show);
    void setCurrent(bool current);

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    static constexpr int segmentsPerChunk = 256;

private:
    struct Chunk {
        QPainterPath path;
        QRectF bounds;
    };
    void rebuildChunk(std::size_t chunk);
    void rebuildComb();
    void updateBounds();

    const model::Document& m_document;
    model::CurveId m_id;
    std::vector<Chunk> m_chunks;
    QPainterPath m_polygon;  // control polygon (also the unsolvable curve's stand-in)
    QPainterPath m_comb;     // needles and envelope
    QRectF m_bounds;
    bool m_solved = false;
    bool m_showPolygon = false;
    bool m_showComb = false;
    bool m_current = false;
};

}  // namespace curves::view
