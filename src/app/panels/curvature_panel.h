#pragma once
// The Curvature dock: the current curve's curvature (signed in 2-D) against arc length, the
// joints marked, the extremes read out, and for a space curve its torsion in a second strip.
// Hovering the graph names a place on the curve (placeHovered, for a marker on the canvas);
// showPlace() puts the graph's cursor where the canvas is hovered. It measures only while shown.

#include "engine/curvature_profile.h"
#include "model/document.h"
#include "model/selection.h"

#include <QWidget>

#include <optional>

class QLabel;
class QTimer;

namespace curves::app {

class CurvatureGraph;

class CurvaturePanel final : public QWidget {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(CurvaturePanel)

public:
    CurvaturePanel(const model::Document& document, const model::Selection& selection, QWidget* parent = nullptr);

    [[nodiscard]] const engine::CurvatureProfile& profile() const noexcept { return m_profile; }
    [[nodiscard]] CurvatureGraph* graph() const noexcept { return m_graph; }
    [[nodiscard]] QString readout() const;
    // The graph's cursor at this place of the current curve, or none.
    void showPlace(std::optional<engine::ProfilePlace> place);
    void refresh();
    // Shown and in front (the dock's visibilityChanged; a tab behind another stays isVisible()):
    // only then does the panel measure.
    void setActive(bool active);

signals:
    void placeHovered(curves::model::CurveId curve, int segment, double t);
    void hoverLeft();

private:
    const model::Document& m_document;
    const model::Selection& m_selection;
    engine::CurvatureProfile m_profile;
    CurvatureGraph* m_graph;
    QLabel* m_readout;
    QTimer* m_timer;
    bool m_active = false;
};

// The plot itself: curves of kappa (and tau) over s, drawn with QPainter.
class CurvatureGraph final : public QWidget {
    Q_OBJECT

public:
    explicit CurvatureGraph(QWidget* parent = nullptr);
    void setProfile(const engine::CurvatureProfile* profile, const QString& unit);
    void setCursorLength(std::optional<double> s);
    [[nodiscard]] std::optional<double> cursorLength() const noexcept { return m_cursor; }
    // Where a widget x falls in arc length, and back (for tests and the hover).
    [[nodiscard]] double lengthAt(double x) const;
    [[nodiscard]] double xAt(double s) const;
    [[nodiscard]] QSize sizeHint() const override { return {420, 220}; }

signals:
    void hovered(double s);
    void left();

protected:
    void paintEvent(QPaintEvent* event) override;
    void mouseMoveEvent(QMouseEvent* event) override;
    void leaveEvent(QEvent* event) override;

private:
    [[nodiscard]] QRectF plotRect() const;

    const engine::CurvatureProfile* m_profile = nullptr;
    QString m_unit;
    std::optional<double> m_cursor;
};

}  // namespace curves::app
