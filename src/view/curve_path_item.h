#pragma once
// One curve on the canvas: the path built from the engine's exact Bézier pieces (cubicTo, never a
// polyline), optionally its control polygon and curvature comb. A curve that cannot be solved is
// drawn as a dashed red control polygon. The path is kept in chunks of segments, so a local edit
// rebuilds only the chunks it touched and paint() draws only the chunks it is asked to.
// Level of detail: where a chunk's segments are only a few pixels long on screen, it is drawn
// from its exact flattening to 0.2 pixel, cached for the zoom (the same pixels, without Qt
// flattening tens of thousands of cubics for every repaint). paint() only paints: every geometry
// computation happens in refresh() and setPixelSize().

#include "model/document.h"
#include "view/scene_coordinates.h"

#include <QGraphicsItem>
#include <QPainterPath>
#include <QPolygonF>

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
    void setPixelSize(double sceneUnitsPerPixel);  // the view's zoom, for bounds that hold the stroke

    [[nodiscard]] QRectF boundingRect() const override;
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;

    static constexpr int segmentsPerChunk = 64;  // small: a local edit repaints little

private:
    struct Chunk {
        QPainterPath path;  // built only when the chunk is drawn as a path
        QRectF bounds;      // of the control points: holds the curve
        int segments = 0;
        QPolygonF detail;  // the flattening drawn at this zoom, or empty to draw the path
    };
    void updateDetail(Chunk& chunk, int firstSegment) const;
    void buildPath(Chunk& chunk, int firstSegment) const;
    void rebuildChunk(std::size_t chunk);
    void rebuildComb();
    void updateBounds(bool repaint);
    [[nodiscard]] double strokePadding() const;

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
    double m_pixel = 1.0;
};

}  // namespace curves::view
