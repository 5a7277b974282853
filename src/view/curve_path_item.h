#pragma once
// One curve on the canvas: the path built from the engine's exact Bézier pieces (cubicTo, never a
// polyline), optionally its control polygon and curvature comb. A curve that cannot be solved is
// drawn as a dashed red control polygon. Everything is kept in chunks (segments for the path and
// the comb, points for the polygon), so a local edit rebuilds and repaints only the chunks it
// touched, with the polygon and comb shown too, and paint() draws only the exposed chunks.
// Level of detail: where a chunk's segments are only a few pixels long on screen, it is drawn
// from its exact flattening to 0.2 pixel, cached for the zoom. A chunk's flattening or path is
// made when it is first painted at a zoom (so opening or zooming costs what is seen, once);
// everything that decides the bounds happens in the refresh functions and setPixelSize().

#include "model/document.h"
#include "view/curvature_comb.h"
#include "view/scene_coordinates.h"

#include <QGraphicsItem>
#include <QPainterPath>
#include <QPolygonF>

namespace curves::view {

class CurveLayer;

class CurvePathItem final : public QGraphicsItem {
public:
    // `view` (the scene's) says which plane the curve is seen in; it outlives the item.
    CurvePathItem(const model::Document& document, model::CurveId id, const Projection& view = topView);

    [[nodiscard]] model::CurveId curveId() const noexcept { return m_id; }
    enum { Type = CurvePathItemType };  // what qgraphicsitem_cast compares
    [[nodiscard]] int type() const override { return Type; }

    void refresh();                                   // everything: points, kind, solvability
    void refreshSegments(int firstSegment, int count);  // those segments were re-solved
    void refreshPoints(int first, int last);          // those points moved (the polygon)
    void refreshStyle();                              // colour or width
    void setShowControlPolygon(bool show);
    void setShowComb(bool show);
    void setCombScale(double scale);  // needle length per unit curvature (document units squared)
    void setCurrent(bool current);
    void setHighlighted(bool on);  // one of several whole curves selected: a blue halo under the stroke
    void setPixelSize(double sceneUnitsPerPixel);  // the view's zoom: detail, comb density, hairlines

    // Largest |curvature| among the comb's needles (0 while the comb is hidden).
    [[nodiscard]] double combMaxCurvature() const noexcept { return m_combMax; }
    // Segment chunks built since the item was made: what a test counts to see that a local edit
    // rebuilds only what it touched.
    [[nodiscard]] long long chunkBuilds() const noexcept { return m_chunkBuilds; }

    [[nodiscard]] QRectF boundingRect() const override;
    // A curve of a CurveLayer is drawn by it and is in no scene, unless it is dense enough to
    // keep a pixmap cache of its own: then it is the layer's child, and Qt paints it. paint()
    // draws it either way.
    void paint(QPainter* painter, const QStyleOptionGraphicsItem* option, QWidget* widget) override;
    [[nodiscard]] bool drawnByLayer() const { return m_layer && cacheMode() == NoCache; }
    void setLayer(CurveLayer* layer);  // CurveLayer's: the layer the curve now belongs to, or none

    // Segments a chunk holds: few, so that a local edit repaints little (a chunk is repainted
    // whole), but more on a curve dense enough for its pixmap cache, whose chunks are small on
    // screen and many (their count is memory and a loop per paint).
    static constexpr int fewSegmentsPerChunk = 16;
    static constexpr int denseSegmentsPerChunk = 64;
    static constexpr int cachedSegments = 4096;  // from this many on, painted through a device pixmap cache
    [[nodiscard]] int segmentsPerChunk() const noexcept { return m_segmentsPerChunk; }
    static constexpr int pointsPerChunk = 64;

private:
    struct Chunk {
        QPainterPath path;  // built only when the chunk is drawn as a path
        QRectF bounds;      // of the control points: holds the curve
        int segments = 0;
        QPolygonF detail;  // the flattening drawn at this zoom, or empty to draw the path
        double detailPixel = 0.0;  // the zoom detail and path were made for (0: not yet)
        CombRun comb;
        QPainterPath combPath;
        [[nodiscard]] QRectF extent() const;  // everything the chunk draws
    };
    struct PolygonChunk {
        QPainterPath path;
        QRectF bounds;
    };
    QVariant itemChange(GraphicsItemChange change, const QVariant& value) override;
    [[nodiscard]] const engine::PiecewiseCurve* curve() const;
    void choosePainter();  // the layer, or the item itself as the layer's child (cached)
    [[nodiscard]] CurveLayer* layer() const;  // the layer drawing the curve, if one does
    void repaint(const QRectF& area = {});  // where the curve is drawn (null: all of it)
    void buildChunk(std::size_t chunk);
    void prepareToDraw(Chunk& chunk, int firstSegment) const;  // detail or path, for this zoom
    void updateDetail(Chunk& chunk, int firstSegment) const;
    void buildPath(Chunk& chunk, int firstSegment) const;
    void sampleCombOf(Chunk& chunk, int firstSegment) const;
    void buildPolygonChunk(std::size_t chunk);
    void rebuildPolygon();
    void updateCombMax();
    // Grows the bounds to hold `dirty` and everything, then repaints `dirty` (all when `whole`).
    void changed(const QRectF& dirty, bool whole);
    [[nodiscard]] double strokePadding() const;

    const model::Document& m_document;
    model::CurveId m_id;
    const Projection* m_view;
    CurveLayer* m_layer = nullptr;
    std::vector<Chunk> m_chunks;
    std::vector<PolygonChunk> m_polygon;  // control polygon (also the unsolvable curve's stand-in)
    QRectF m_bounds;
    bool m_solved = false;
    bool m_showPolygon = false;
    bool m_showComb = false;
    bool m_current = false;
    bool m_highlighted = false;
    double m_pixel = 1.0;
    int m_segmentsPerChunk = fewSegmentsPerChunk;
    double m_combScale = 1.0;
    double m_combMax = 0.0;
    long long m_chunkBuilds = 0;
};

}  // namespace curves::view
