#pragma once
// The Properties dock for the current curve: kind, closed, dimension, parameterization, tension
// (a slider and a spin box; a slider drag is one undo step, the curve follows live), start and
// end conditions with their slopes, stroke colour and width; read-outs of the segment count, arc
// length and bounding box; and, in red, why the curve cannot be drawn. Every edit goes through
// the Editor; the panel only mirrors the document.

#include "model/editor.h"
#include "model/selection.h"

#include <QWidget>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QPushButton;
class QSlider;
class QTimer;

namespace curves::app {

class PropertiesPanel final : public QWidget {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PropertiesPanel)

public:
    PropertiesPanel(model::Document& document, model::Editor& editor, model::Selection& selection, QWidget* parent = nullptr);

    [[nodiscard]] QSlider* tensionSlider() const noexcept { return m_tensionSlider; }
    [[nodiscard]] QDoubleSpinBox* tensionSpin() const noexcept { return m_tensionSpin; }
    [[nodiscard]] QComboBox* kindBox() const noexcept { return m_kind; }
    [[nodiscard]] QLabel* diagnostics() const noexcept { return m_problem; }

private:
    struct EndEditor {
        QComboBox* condition = nullptr;
        QDoubleSpinBox* slope[3] = {};
    };
    void build();
    void refresh();          // widgets from the document (signals blocked)
    void refreshReadouts();  // arc length and bounds: debounced, they cost O(n)
    void commitEnd(bool atEnd);
    [[nodiscard]] const model::CurveData* current() const;

    model::Document& m_document;
    model::Editor& m_editor;
    model::Selection& m_selection;
    QComboBox* m_kind = nullptr;
    QCheckBox* m_closed = nullptr;
    QComboBox* m_dimension = nullptr;
    QComboBox* m_parameterization = nullptr;
    QSlider* m_tensionSlider = nullptr;
    QDoubleSpinBox* m_tensionSpin = nullptr;
    EndEditor m_start, m_end;
    QPushButton* m_color = nullptr;
    QDoubleSpinBox* m_width = nullptr;
    QLabel* m_segments = nullptr;
    QLabel* m_length = nullptr;
    QLabel* m_bounds = nullptr;
    QLabel* m_problem = nullptr;
    QTimer* m_readoutTimer = nullptr;
    quint64 m_sliderGesture = 0;
};

}  // namespace curves::app
