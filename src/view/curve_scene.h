#pragma once
// The canvas's scene: one CurvePathItem per curve and one HandlesItem for the current curve, kept
// in step with the document through its fine-grained signals (nothing is rebuilt for a one-point
// change). The scene owns the mouse gestures: dragging points and handles (one undo step, Escape
// cancels), rubber-band selection, Shift/Ctrl-click, the Add tool, double-click to insert a point
// on a curve, Delete, and arrow-key nudges by one grid step (Shift: ten).

#include "model/document.h"
#include "model/editor.h"
#include "model/selection.h"
#include "engine/affine_map.h"
#include "view/curve_groups.h"
#include "view/handles_item.h"
#include "view/object_snap.h"
#include "view/transform_gesture.h"

#include <QGraphicsScene>

#include <memory>
#include <optional>
#include <unordered_map>

class QGraphicsEllipseItem;
class QGraphicsRectItem;

namespace curves::model {
class PointDrag;
}

namespace curves::view {

class CurvePathItem;
class JointMarksItem;
class KindGhostsItem;
class MeasureItem;
class SnapMarkItem;
class TransformFrameItem;

class CurveScene final : public QGraphicsScene {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(CurveScene)

public:
    // Transform: a frame around the selection whose grips scale and rotate it (curve_scene_transform.cpp)
    enum class Tool { Select, Add, Measure, Transform };

    CurveScene(const model::Document& document, model::Editor& editor, model::Selection& selection,
               QObject* parent = nullptr);
    ~CurveScene() override;

    void setTool(Tool tool);
    [[nodiscard]] Tool tool() const noexcept { return m_tool; }
    void setNewCurveKind(engine::CurveKind kind) { m_newCurveKind = kind; }
    [[nodiscard]] engine::CurveKind newCurveKind() const noexcept { return m_newCurveKind; }
    void setSnapToGrid(bool snap) { m_snap = snap; }
    // Snapping to the drawing's points, ends, midpoints, intersections and curves (object_snap.h),
    // within snapPixels of the cursor, before the grid; Alt suspends both.
    void setSnapToObjects(bool snap) { m_objectSnap = snap; }
    [[nodiscard]] const SnapMarkItem& snapMark() const noexcept { return *m_snapMark; }
    static constexpr double snapPixels = 10.0;
    void setGridStep(double step) { m_gridStep = step; }
    [[nodiscard]] double gridStep() const noexcept { return m_gridStep; }
    void setPixelSize(double sceneUnitsPerPixel);
    void setShowControlPolygon(bool show);
    void setShowComb(bool show);
    void setShowContinuity(bool show);  // marks at the current curve's joints, coloured G2 / G1 / G0
    [[nodiscard]] const JointMarksItem& jointMarks() const noexcept { return *m_marks; }
    void setCompareKinds(bool show);  // the current curve's points under the other interpolating kinds
    [[nodiscard]] const KindGhostsItem& kindGhosts() const noexcept { return *m_ghosts; }
    // The comb's scale: needle length per unit curvature. Automatic (the default) keeps the
    // longest needle at combViewFraction of the view's smaller side.
    void setCombScale(double scale);
    void setAutomaticCombScale();
    [[nodiscard]] double combScale() const noexcept { return m_combScale; }
    void setViewExtent(double sceneUnits);  // the view's smaller side, in scene units
    // The curves of `sceneRect` stacked strictly between zAbove and zBelow (their rows), as their
    // layers draw them: what a view's drag backdrop paints (view/drag_backdrop.h).
    void paintCurves(QPainter* painter, const QRectF& sceneRect, double zAbove, double zBelow) const;
    static constexpr double combViewFraction = 0.15;

    // The items' bounds: every visible curve and the handles, padded by a few pixels (the room
    // the view scrolls in; cached, cheap).
    [[nodiscard]] QRectF contentRect() const;
    // The visible curves and their points as seen, exactly (Zoom to Fit: independent of the zoom
    // before it). A single point: an empty rectangle at it; nothing: an empty one at the origin.
    [[nodiscard]] QRectF drawingRect() const;
    // The topmost visible curve within a few pixels of scenePos, and where on it.
    struct CurveHit {
        model::CurveId id;
        int segment = 0;
        double t = 0.0;
    };
    [[nodiscard]] std::optional<CurveHit> curveAt(const QPointF& scenePos) const;
    [[nodiscard]] std::optional<HandleRef> handleAt(const QPointF& scenePos) const;
    [[nodiscard]] bool isDragging() const noexcept { return m_drag.active; }

    // The Measure tool's last result (curve_scene_measure.cpp), in document coordinates.
    struct Measurement {
        engine::Vec3 from = engine::Vec3::Zero(), to = engine::Vec3::Zero();
        double distance = 0.0;
        double angleDegrees = 0.0;        // of the line in the view's plane, from its horizontal axis
        std::optional<double> arcLength;  // along one curve, when both places are on it
        std::optional<double> radius;     // of curvature at the first place, when it is on a curve (inf: straight)
    };
    [[nodiscard]] const std::optional<Measurement>& lastMeasurement() const noexcept { return m_lastMeasurement; }
    [[nodiscard]] const MeasureItem& measureItem() const noexcept { return *m_measure; }
    [[nodiscard]] const TransformFrameItem& transformFrameItem() const noexcept { return *m_transformFrame; }
    void setUnitName(const QString& unit) { m_unit = unit; }

    // The Curvature panel's link: a marker at a place the panel names, and while tracking, the
    // place of the current curve under the cursor (currentCurveHovered, segment -1 when none).
    void setCursorMarker(std::optional<engine::Vec3> at);
    [[nodiscard]] std::optional<QPointF> cursorMarker() const;
    void setTrackCurrentCurve(bool track) { m_track = track; }

    // Typed coordinates (the Add tool): the point joins the current curve, or starts a new one.
    void addTypedPoint(const engine::Vec3& p);
    [[nodiscard]] engine::Vec3 lastPlacedPoint() const;  // the current curve's last point, or the origin
    void deleteSelectedPoints();
    void nudgeSelection(double dx, double dy);
    void cancelGesture();

    // The view plane (View > Top, Front, Right): every item is rebuilt as seen from there.
    void setPlane(Plane plane);
    [[nodiscard]] const Projection& projection() const noexcept { return m_projection; }
    // The item drawing a curve (its layer's: in no scene unless it keeps a pixmap cache), or null.
    [[nodiscard]] CurvePathItem* itemOf(model::CurveId id) const;
    [[nodiscard]] const CurveGroups& groups() const noexcept { return m_groups; }

signals:
    void cursorMoved(const QPointF& inPlane);  // the two document coordinates the view shows
    void planeChanged(curves::view::Plane plane);
    void message(const QString& text);  // for the status bar: why something did not happen
    void combScaleChanged(double scale, bool automatic);
    void currentCurveHovered(int segment, double t);
    void contextMenuWanted(const QPoint& screenPos, curves::model::CurveId curve, int pointIndex, int segment, double t);
    // The Transform tool's result, for the window to apply to the selection as its dialog does.
    void transformRequested(const curves::engine::AffineMap& map, const QString& description);

protected:
    bool event(QEvent* event) override;
    void mousePressEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseMoveEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseReleaseEvent(QGraphicsSceneMouseEvent* event) override;
    void mouseDoubleClickEvent(QGraphicsSceneMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QGraphicsSceneContextMenuEvent* event) override;

private:
    struct Drag {
        bool active = false;
        bool band = false;
        bool refused = false;  // a locked curve: the press is held, nothing moves
        HandleRef handle;
        QPointF pressPos;
        std::unique_ptr<model::PointDrag> live;  // points or a tangent, off the undo stack until release
        QGraphicsRectItem* bandItem = nullptr;
        bool additive = false;
    };

    void rebuildItems();
    [[nodiscard]] static QRectF withRoom(const QRectF& drawing);
    void cover(const CurvePathItem& item);  // grows the scene's rectangle to hold the item
    // A configured item for the curve, in no scene yet (CurveGroups places it).
    [[nodiscard]] CurvePathItem* makeItem(model::CurveId id);
    void applyCombScale(double scale);
    void fitCombScale(bool exactly);
    void restack(int first = 0, int last = -1);  // z = row for the rows [first, last), -1: to the end
    void onCurrentCurveChanged(model::CurveId id);
    void highlightSelectedCurves();
    void trackCurrentCurve(const QPointF& pos);
    [[nodiscard]] QPointF snapped(const QPointF& scenePos, Qt::KeyboardModifiers modifiers) const;
    [[nodiscard]] std::optional<SnapTarget> objectSnap(const QPointF& scenePos, Qt::KeyboardModifiers modifiers) const;
    void beginHandleDrag(const HandleRef& handle, const QPointF& pos, Qt::KeyboardModifiers modifiers);
    void refuseDrag(const model::CurveData& curve);
    void dragTo(const QPointF& pos, Qt::KeyboardModifiers modifiers);
    void endDrag(bool commit);  // release (commit) or Escape, a tool change, a new document
    void addPointAt(const QPointF& pos, Qt::KeyboardModifiers modifiers);
    // A moved point of a graph (function, polynomial) stays in the plane z = 0, with a word why.
    [[nodiscard]] engine::Vec3 keepPlanar(const model::CurveData& curve, engine::Vec3 p);
    // Where the Add tool puts a point clicked at `at` on `curve`: at its nearest point's depth.
    [[nodiscard]] engine::Vec3 placedAt(const model::CurveData& curve, const QPointF& at);
    void finishBand(const QPointF& pos);
    // the Measure tool (curve_scene_measure.cpp)
    struct MeasurePick {
        engine::Vec3 at = engine::Vec3::Zero();
        QPointF scene;
        std::optional<CurveHit> onCurve;
    };
    [[nodiscard]] MeasurePick measurePick(const QPointF& pos, Qt::KeyboardModifiers modifiers) const;
    void showMeasure(const MeasurePick& from, const MeasurePick& to, bool complete);
    void measurePress(const QPointF& pos, Qt::KeyboardModifiers modifiers);
    void measureMove(const QPointF& pos, Qt::KeyboardModifiers modifiers);
    void clearMeasure();
    // the Transform tool (curve_scene_transform.cpp)
    struct TransformGesture {
        bool active = false;
        bool sticky = false;  // pressed and let go without moving: it follows the cursor until a click
        Grip grip = Grip::None;
        QPointF pressPos;
        QRectF frame;
        double depth = 0.0;  // the frame's centre's depth coordinate
        QString typed;       // a value typed during the gesture
    };
    void connectTransformTool();
    // While a curve is dragged the views paint the others from pictures (view/drag_backdrop.h).
    void connectLiveEdits();
    void liftForDrag(CurvePathItem* item);  // nullptr: none
    void refreshTransformFrame();
    bool transformPress(const QPointF& pos, Qt::KeyboardModifiers modifiers);
    void transformMove(const QPointF& pos, Qt::KeyboardModifiers modifiers);
    void transformRelease(const QPointF& pos, Qt::KeyboardModifiers modifiers);
    bool transformKey(QKeyEvent* event);
    void previewTransform(const std::optional<GestureAmount>& amount, const QPointF& at);
    void finishTransform(const std::optional<GestureAmount>& amount);
    void cancelTransform();

    Projection m_projection;  // before the items, which keep a pointer to it
    const model::Document& m_document;
    model::Editor& m_editor;
    model::Selection& m_selection;
    std::unordered_map<model::CurveId, CurvePathItem*> m_items;
    CurveGroups m_groups{*this};  // the parents of the items
    HandlesItem* m_handles = nullptr;
    JointMarksItem* m_marks = nullptr;
    KindGhostsItem* m_ghosts = nullptr;
    MeasureItem* m_measure = nullptr;
    std::optional<MeasurePick> m_measureStart;  // the first place, while the second is sought
    std::optional<Measurement> m_lastMeasurement;
    TransformFrameItem* m_transformFrame = nullptr;
    TransformGesture m_transform;
    QString m_unit;
    QGraphicsEllipseItem* m_cursorMarker = nullptr;
    bool m_track = false;
    bool m_objectSnap = true;
    SnapExclusion m_snapExclusion;
    SnapMarkItem* m_snapMark = nullptr;
    Tool m_tool = Tool::Select;
    engine::CurveKind m_newCurveKind = engine::CurveKind::CatmullRom;
    bool m_snap = false;
    double m_gridStep = 1.0;
    double m_pixel = 1.0;
    bool m_showPolygon = false;
    bool m_showComb = false;
    bool m_combAutomatic = true;
    double m_combScale = 1.0;
    double m_viewExtent = 0.0;
    Drag m_drag;
};

}  // namespace curves::view
