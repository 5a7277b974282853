#pragma once
// Curve ▸ Fit…: the current curve's points (or, for a Bézier or B-spline curve, dense samples of
// it) replaced by a curve with few control points within a tolerance in the drawing's units: a
// Bézier chain with corners (Schneider) or a cubic B-spline. How many control points and the
// largest deviation are shown before anything is applied; Fit applies it as one undo step.

#include "engine/fit.h"
#include "model/project.h"

#include <QDialog>

class QComboBox;
class QDoubleSpinBox;
class QLabel;
class QTimer;

namespace curves::app {

class FitDialog final : public QDialog {
    Q_OBJECT

public:
    FitDialog(const model::CurveData& curve, const QString& units, QWidget* parent = nullptr);

    [[nodiscard]] const engine::FitResult& result() const noexcept { return m_result; }
    // The points fitted: the curve's own, or samples of a curve that does not pass through them.
    [[nodiscard]] static std::vector<engine::Vec3> dataOf(const model::CurveData& curve);

private:
    void refit();

    std::vector<engine::Vec3> m_data;
    bool m_closed = false;
    engine::FitResult m_result;
    QComboBox* m_method;
    QDoubleSpinBox* m_tolerance;
    QDoubleSpinBox* m_corner;
    QLabel* m_summary;
    QTimer* m_debounce;
};

}  // namespace curves::app
