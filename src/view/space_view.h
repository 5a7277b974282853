#pragma once
// The 3-D view: the drawing seen from any side, orthographic by default or in perspective,
// painted with QPainter (no OpenGL). Left or middle drag orbits, Shift+drag pans, the wheel zooms
// about the cursor; buttons give the standard views (Top, Front, Right, Isometric), perspective
// and Fit, and an axis triad shows the orientation. The grid lies in the plane z = 0. Curves are
// exact in orthographic (a view of a Bézier is the Bézier of its viewed controls) and flattened
// to a third of a pixel in perspective. The current curve's points can be selected (click,
// Shift/Ctrl to add) and dragged in the plane facing the viewer; a graph's points stay in z = 0.
// Navigation changes the camera only, never the document.

#include "model/document.h"
#include "model/editor.h"
#include "model/selection.h"
#include "view/space_camera.h"

#include <QPainterPath>
#include <QWidget>

#include <memory>
#include <optional>
#include <unordered_map>

namespace curves::model {
class PointDrag;
}

namespace curves::view {

class SpaceView final : public QWidget {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(SpaceView)

public:
    SpaceView(const model::Document& document, model::Editor& editor, model::Selection& selection, QWidget* parent = nullptr);
    ~SpaceView() override;

    [[nodiscard]] const SpaceCamera& camera() const noexcept { return m_camera; }
    void setCamera(const SpaceCamera& camera);
    void setStandardView(engine::StandardView view);
    void setPerspective(bool on);
    void setShowGrid(bool show);
    void setActivePane(bool active);  // as CurveView::setActivePane
    // The Add tool is on: a click here says where points are added (the 2-D views), and selects nothing.
    void setAddTool(bool on) { m_addTool = on; }
    // Where a document point appears in the widget (nothing: behind the eye).
    [[nodiscard]] std::optional<QPointF> toWidget(const engine::Vec3& p) const { return m_camera.toScreen(p); }
    // Fit now, and again whenever the view is resized, until the user navigates (as CurveView).
    void fitUntilUserNavigates();
    // The visible curves and their points, in document coordinates (kept until the document changes).
    [[nodiscard]] engine::Box contentBox() const;

public slots:
    void zoomToFit();
    void zoomIn();
    void zoomOut();
    void cancelGesture();

signals:
    void cameraChanged();
    void message(const QString& text);
    void contextMenuWanted(const QPoint& screenPos, curves::model::CurveId curve, int pointIndex, int segment, double t);

protected:
    bool event(QEvent* event) override;
    void paintEvent(QPaintEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void contextMenuEvent(QContextMenuEvent* event) override;

private:
    enum class Gesture { None, Click, Orbit, Pan, Points, Refused };

    void buildButtons();
    void cameraMoved(bool byUser);
    void forget(model::CurveId id);  // its cached screen path
    [[nodiscard]] const QPainterPath& pathOf(const model::CurveData& curve);
    [[nodiscard]] std::optional<int> pointAt(const QPointF& pos) const;
    [[nodiscard]] model::CurveId curveAt(const QPointF& pos);
    void beginPointDrag(int index, Qt::KeyboardModifiers modifiers);
    void dragPointsTo(const QPointF& pos);
    void endGesture(bool commit);
    // space_view_paint.cpp
    void paintGrid(QPainter& painter) const;
    void paintPoints(QPainter& painter) const;
    void paintTriad(QPainter& painter) const;
    void paintLabel(QPainter& painter) const;

    const model::Document& m_document;
    model::Editor& m_editor;
    model::Selection& m_selection;
    SpaceCamera m_camera;
    bool m_showGrid = true;
    bool m_autoFit = true;
    bool m_activePane = false;
    bool m_addTool = false;
    std::unordered_map<model::CurveId, QPainterPath> m_paths;  // each curve as seen now, in widget pixels
    mutable std::optional<engine::Box> m_box;                  // contentBox(), for the grid of every paint
    Gesture m_gesture = Gesture::None;
    QPointF m_pressPos, m_lastPos;
    SpaceCamera m_cameraAtPress;  // Escape puts an orbit or a pan back
    std::unique_ptr<model::PointDrag> m_drag;
    QWidget* m_buttons = nullptr;
};

}  // namespace curves::view
