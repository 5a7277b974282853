#pragma once
// Edit > Transform: Move, Rotate, Scale and Mirror with typed numbers, one tab each. The dialog
// only builds the map and names it; the window applies it to the selection through the Editor.

#include "engine/affine_map.h"

#include <QDialog>

class QCheckBox;
class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTabWidget;

namespace curves::app {

class TransformDialog final : public QDialog {
    Q_OBJECT

public:
    enum class Mode { Move, Rotate, Scale, Mirror };

    // `centre` is the selection's (the default pivot); `spatial`: a 3-D curve is among the targets,
    // so z fields and rotation axes are offered; `unit` labels the lengths.
    TransformDialog(Mode mode, const engine::Vec3& centre, bool spatial, const QString& unit, QWidget* parent = nullptr);

    [[nodiscard]] Mode mode() const;
    void setMode(Mode mode);
    [[nodiscard]] engine::AffineMap map() const;
    // For the History panel and the status bar: "Move by (10, 0)", "Rotate by 30° about (2, 1)".
    [[nodiscard]] QString description() const;
    // Why OK is disabled (a zero scale factor, a mirror line of two equal points), or empty.
    [[nodiscard]] QString problem() const;

private:
    QWidget* buildMove();
    QWidget* buildRotate();
    QWidget* buildScale();
    QWidget* buildMirror();
    QDoubleSpinBox* lengthField(const QString& name, double value);
    QComboBox* pivotChoice(const QString& name);
    [[nodiscard]] engine::Vec3 pivot(const QComboBox* choice, QDoubleSpinBox* const* fields) const;
    void updateState();

    engine::Vec3 m_centre;
    bool m_spatial;
    QString m_unit;
    QTabWidget* m_tabs = nullptr;
    QDoubleSpinBox* m_move[3] = {};
    QDoubleSpinBox* m_angle = nullptr;
    QComboBox* m_axis = nullptr;
    QComboBox* m_rotatePivot = nullptr;
    QDoubleSpinBox* m_rotateAt[3] = {};
    QCheckBox* m_uniform = nullptr;
    QDoubleSpinBox* m_factor[3] = {};
    QComboBox* m_scalePivot = nullptr;
    QDoubleSpinBox* m_scaleAt[3] = {};
    QComboBox* m_mirrorLine = nullptr;
    QDoubleSpinBox* m_mirrorA[2] = {};
    QDoubleSpinBox* m_mirrorB[2] = {};
    QLabel* m_problem = nullptr;
};

}  // namespace curves::app
