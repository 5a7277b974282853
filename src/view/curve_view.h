#pragma once
// The canvas widget: a QGraphicsView over a CurveScene with CAD navigation. The wheel zooms about
// the cursor; the middle button or Space+drag pans; Zoom to Fit and Actual Size (1 mm on screen
// per mm of document, at the screen's DPI). The background is an adaptive grid in document units
// with labelled major lines and the axes; its minor step is the scene's snap and nudge step.

#include "model/project.h"

#include <QGraphicsView>

class QLineEdit;

namespace curves::view {

class CurveScene;
class DragBackdrop;

class CurveView final : public QGraphicsView {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(CurveView)

public:
    explicit CurveView(CurveScene* scene, QWidget* parent = nullptr);

    void setUnits(model::Units units);
    void setShowGrid(bool show);
    // A grid step in document units that snapping and the arrow keys use at every zoom (drawn
    // coarser by tens where it would crowd the screen), or 0: a step that adapts to the zoom.
    void setFixedGridStep(double step);
    [[nodiscard]] double fixedGridStep() const noexcept { return m_fixedGridStep; }
    [[nodiscard]] double gridStep() const;  // the snapping step in document units
    // One of several views side by side, the one the zoom commands act on: a coloured frame.
    void setActivePane(bool active);

    [[nodiscard]] double zoom() const;            // screen pixels per document unit
    [[nodiscard]] double actualSizeZoom() const;  // the zoom at which the drawing shows at true size
    [[nodiscard]] double zoomPercent() const { return 100.0 * zoom() / actualSizeZoom(); }
    void zoomAt(const QPoint& viewportPos, double factor);
    // Fit now, and again whenever the view is resized, until the user zooms or pans (a document
    // just opened fits the window however the docks settle).
    void fitUntilUserNavigates();
    // The Add tool's coordinate field at the cursor (typing a digit, sign, point or @ opens it),
    // or null while closed.
    [[nodiscard]] QLineEdit* coordinateField() const noexcept { return m_coordinates; }

public slots:
    void zoomIn();
    void zoomOut();
    void zoomToFit();
    void actualSize();

signals:
    void zoomChanged(double percent);

protected:
    bool event(QEvent* event) override;
    void wheelEvent(QWheelEvent* event) override;
    void mousePressEvent(QMouseEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void mouseReleaseEvent(QMouseEvent* event) override;
    void keyPressEvent(QKeyEvent* event) override;
    void keyReleaseEvent(QKeyEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;
    void drawBackground(QPainter* painter, const QRectF& rect) override;
    void drawForeground(QPainter* painter, const QRectF& rect) override;
    void scrollContentsBy(int dx, int dy) override;

private:
    void openCoordinateField(const QString& firstKey);
    void placeTypedPoint();
    void closeCoordinateField();
    bool eventFilter(QObject* watched, QEvent* event) override;
    void drawViewName(QPainter* painter) const;
    void paintBackground(QPainter* painter, const QRectF& rect) const;  // white, and the grid
    void applyZoom(double pixelsPerUnit, const QPointF& keepScenePoint, const QPoint& atViewport);
    void zoomChangedInternally();
    void updateSceneRect();
    [[nodiscard]] double drawnGridStep() const;  // the minor lines': the grid step, or tens of it
    [[nodiscard]] QFont labelFont() const;

    CurveScene* m_scene;
    DragBackdrop* m_backdrop = nullptr;  // a child of the viewport
    model::Units m_units = model::Units::Millimetres;
    bool m_showGrid = true;
    double m_fixedGridStep = 0.0;
    bool m_spaceHeld = false;
    bool m_panning = false;
    bool m_autoFit = false;
    bool m_activePane = false;
    QPoint m_panFrom;
    QLineEdit* m_coordinates = nullptr;
};

}  // namespace curves::view
