#pragma once
// While a curve is dragged, a view keeps pictures of everything else the curves' layers and its
// background draw: two images of the viewport, one of what lies below the dragged curve (the
// background, the grid and the curves before it) and one of the curves after it, painted a tile
// at a time the first time a repaint reaches the tile. (Images of the whole viewport, not of a
// tile: Qt clips an antialiased stroke to the image it paints, and a stroke clipped at a tile's
// edge or its clip is shaded a little otherwise than the viewport's own paint shades it.) A repaint of the drag then copies two tiles' pixels and
// draws the one curve between them, whatever number of curves the changed pixels cross (at
// zoom-to-fit of 100,000 curves, hundreds under a handle). CAD programs keep such a buffer of
// the unchanging entities for their live previews. The tiles are thrown away when the view's
// transform changes, where another curve repaints, and when the drag ends; then the view paints
// again, its own way, what it showed from them.

#include <QImage>
#include <QObject>
#include <QRectF>
#include <QTransform>

#include <functional>
#include <unordered_set>

class QGraphicsItem;
class QGraphicsScene;
class QGraphicsView;
class QPainter;

namespace curves::view {

class DragBackdrop final : public QObject {
    Q_OBJECT

public:
    // Paints the background and grid of a scene rectangle; and the curves of the scene
    // rectangle whose z lies strictly between the bounds.
    using BackgroundPainter = std::function<void(QPainter*, const QRectF&)>;
    using CurvesPainter = std::function<void(QPainter*, const QRectF&, double zAbove, double zBelow)>;

    // Lives as a child of the view's viewport, where the curve layers find it.
    DragBackdrop(QGraphicsView& view, BackgroundPainter background, CurvesPainter curves);
    ~DragBackdrop() override;
    [[nodiscard]] static DragBackdrop* of(const QWidget* viewport);

    static constexpr int tilePixels = 64;

    // The curve item the drag moves (drawn by its layer, at its z); nullptr ends the lift.
    void lift(QGraphicsItem* item);
    [[nodiscard]] const QGraphicsItem* lifted() const noexcept { return m_lifted; }
    // The tiles under a scene rectangle are painted again when next needed.
    void invalidate(const QRectF& sceneRect);
    void clear();

    // From the view's drawBackground: paints `rect` from the tiles with the lifted curve between
    // them and returns true, or returns false when nothing is lifted (then paint as usual).
    bool paint(QPainter* painter, const QRectF& rect);
    // Whether the frame being painted comes from the tiles: the curve layers then paint nothing.
    [[nodiscard]] bool inUse() const noexcept { return m_inUse; }
    [[nodiscard]] static bool inUse(const QWidget* viewport);
    // What a curve item's repaint of `sceneRect` means for the tiles of every view of `scene`
    // (its layer's: the item is in none): unless the item is the lifted one, they are stale.
    static void repainted(const QGraphicsItem& item, const QGraphicsScene* scene, const QRectF& sceneRect);

    [[nodiscard]] int tilesPainted() const noexcept { return m_tilesPainted; }  // for tests

private:
    struct Tile {  // a tile's place: its column and row of tilePixels squares
        int column, row;
        friend bool operator==(const Tile&, const Tile&) = default;
    };
    struct TileHash {
        std::size_t operator()(const Tile& t) const noexcept { return std::hash<long long>()((static_cast<long long>(t.row) << 32) ^ static_cast<unsigned>(t.column)); }
    };
    template <typename Visit>
    static void forEachTile(const QRect& device, Visit visit);  // the tiles a viewport rectangle meets
    void ensureImages();
    void paintTile(int column, int row);

    QGraphicsView& m_view;
    BackgroundPainter m_background;
    CurvesPainter m_curves;
    QGraphicsItem* m_lifted = nullptr;
    QTransform m_transform;  // the viewport transform the tiles were painted with
    QImage m_below, m_above;               // the viewport's size; freed when the drag ends
    QImage m_scratch;                      // where a tile is painted before it is copied
    std::unordered_set<Tile, TileHash> m_tiles;  // the tiles of them painted
    std::unordered_set<Tile, TileHash> m_shown;  // where frames were copied from them
    bool m_inUse = false;
    int m_tilesPainted = 0;
};

}  // namespace curves::view
