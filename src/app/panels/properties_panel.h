#pragma once
// The Properties dock for the current curve (its form is ui/properties_panel.ui): kind, closed,
// dimension, parameterization, tension (a slider drag is one undo step, the curve following
// live), start and end conditions with their slopes, stroke colour and width; read-outs of the
// segment count, arc length and bounding box that follow every change of the curve, a drag's
// included; and why the curve is not drawn. Every edit goes through the Editor.
// What it observes, exactly: the form follows the curve's properties, style and lock; the
// read-outs and the status follow its geometry, measuring only re-solved segments again.

#include "engine/curve_measures.h"
#include "model/editor.h"
#include "model/selection.h"

#include <QWidget>

#include <array>
#include <memory>
#include <vector>

namespace curves::engine {
struct Joint;
}

class QDoubleSpinBox;
class QLabel;
class QSlider;
class QTimer;

namespace Ui {
class PropertiesPanel;
}

namespace curves::app {

class PropertiesPanel final : public QWidget {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PropertiesPanel)

public:
    PropertiesPanel(model::Document& document, model::Editor& editor, model::Selection& selection, QWidget* parent = nullptr);
    ~PropertiesPanel() override;

    [[nodiscard]] QSlider* tensionSlider() const noexcept;
    [[nodiscard]] QDoubleSpinBox* tensionSpin() const noexcept;
    [[nodiscard]] QLabel* diagnostics() const noexcept;

    // Curves with more segments than this are measured at most every readoutInterval ms while
    // they change (a global 10^6-point spline re-solves every segment on every mouse move).
    static constexpr int liveReadoutSegments = 20000;
    static constexpr int readoutInterval = 100;

private:
    void connectEditors();
    void refreshForm();                                  // the fields, from the document
    void geometryChanged(int firstSegment, int count);   // the read-outs and the status
    void showReadouts();
    void showStatus();
    // "G2 at 10, G1 at 2 (curvature jumps up to 35 %)": the joints in a line.
    [[nodiscard]] static QString continuityText(const std::vector<engine::Joint>& joints);
    // 2-D on a curve with z off the plane: asks first (Flatten / Cancel); true to go on.
    bool confirmFlattening();
    void commitEnd(bool atEnd);
    void commitTension(double tension, quint64 gesture);  // cardinal's, or the selected points' of a Hobby spline
    [[nodiscard]] const model::CurveData* current() const;
    [[nodiscard]] std::array<QDoubleSpinBox*, 3> slopeBoxes(bool atEnd) const;  // x, y, z of a clamped end

    model::Document& m_document;
    model::Editor& m_editor;
    model::Selection& m_selection;
    std::unique_ptr<Ui::PropertiesPanel> m_ui;
    engine::CurveMeasures m_measures;
    QTimer* m_readoutTimer = nullptr;
    QColor m_swatch;       // the colour the swatch shows (its style sheet is set only when it changes)
    int m_statusKind = -1;  // likewise for the status label's colour
    quint64 m_sliderGesture = 0;
};

}  // namespace curves::app
