#include "app/fit_dialog.h"

#include "engine/analysis.h"
#include "engine/piecewise_curve.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QLabel>
#include <QPushButton>
#include <QTimer>
#include <QVBoxLayout>

#include <cmath>

namespace curves::app {

namespace {

double extentOf(const std::vector<engine::Vec3>& p)
{
    if (p.empty())
        return 1.0;
    engine::Vec3 lo = p.front(), hi = p.front();
    for (const engine::Vec3& q : p) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    const double e = (hi - lo).norm();
    return e > 0 ? e : 1.0;
}

}  // namespace

std::vector<engine::Vec3> FitDialog::dataOf(const model::CurveData& curve)
{
    if (engine::isInterpolatingKind(curve.spec.kind))
        return curve.spec.points;
    const auto built = engine::PiecewiseCurve::build(curve.spec);
    const auto* solved = std::get_if<engine::PiecewiseCurve>(&built);
    if (!solved)
        return curve.spec.points;
    std::vector<engine::Vec3> samples = engine::flatten(*solved, 1e-5 * extentOf(curve.spec.points));
    if (curve.spec.closed && samples.size() > 1)
        samples.pop_back();  // the closing point is the first again
    return samples;
}

FitDialog::FitDialog(const model::CurveData& curve, const QString& units, QWidget* parent)
    : QDialog(parent), m_data(dataOf(curve)), m_closed(curve.spec.closed)
{
    setObjectName(QStringLiteral("fitDialog"));
    setWindowTitle(tr("Fit %1").arg(curve.name));
    auto* layout = new QVBoxLayout(this);
    auto* intro = new QLabel(tr("Replace the %1 points of %2 by a curve with few control points.").arg(m_data.size()).arg(curve.name.toHtmlEscaped()), this);
    intro->setWordWrap(true);
    layout->addWidget(intro);
    auto* form = new QFormLayout;
    m_method = new QComboBox(this);
    m_method->setObjectName(QStringLiteral("fitMethod"));
    m_method->addItem(tr("Bézier curve with corners (Schneider)"), int(engine::CurveKind::Bezier));
    m_method->addItem(tr("Cubic B-spline (least squares)"), int(engine::CurveKind::BSpline));
    form->addRow(tr("&Method"), m_method);
    const double extent = extentOf(m_data);
    m_tolerance = new QDoubleSpinBox(this);
    m_tolerance->setObjectName(QStringLiteral("fitTolerance"));
    m_tolerance->setDecimals(6);
    m_tolerance->setRange(1e-6, 1e6);
    m_tolerance->setValue(5e-4 * extent);  // 0.05 % of the curve's size
    m_tolerance->setSuffix(QLatin1Char(' ') + units);
    m_tolerance->setToolTip(tr("The largest distance of a point from the fitted curve"));
    form->addRow(tr("&Tolerance"), m_tolerance);
    m_corner = new QDoubleSpinBox(this);
    m_corner->setObjectName(QStringLiteral("fitCorner"));
    m_corner->setRange(1, 179);
    m_corner->setValue(45);
    m_corner->setSuffix(QStringLiteral("°"));
    m_corner->setToolTip(tr("Bézier: where the points turn by more than this, a corner"));
    form->addRow(tr("&Corners over"), m_corner);
    layout->addLayout(form);
    m_summary = new QLabel(this);
    m_summary->setObjectName(QStringLiteral("fitSummary"));
    m_summary->setWordWrap(true);
    layout->addWidget(m_summary);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("&Fit"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    m_debounce = new QTimer(this);
    m_debounce->setSingleShot(true);
    m_debounce->setInterval(150);  // a typed value is refitted once typing pauses
    connect(m_debounce, &QTimer::timeout, this, &FitDialog::refit);
    connect(m_method, &QComboBox::currentIndexChanged, this, [this] {
        m_corner->setEnabled(engine::CurveKind(m_method->currentData().toInt()) == engine::CurveKind::Bezier);
        refit();
    });
    connect(m_tolerance, &QDoubleSpinBox::valueChanged, m_debounce, qOverload<>(&QTimer::start));
    connect(m_corner, &QDoubleSpinBox::valueChanged, m_debounce, qOverload<>(&QTimer::start));
    refit();
}

void FitDialog::refit()
{
    engine::FitOptions options;
    options.tolerance = m_tolerance->value();
    options.closed = m_closed;
    options.cornerDegrees = m_corner->value();
    const bool bezier = engine::CurveKind(m_method->currentData().toInt()) == engine::CurveKind::Bezier;
    m_result = bezier ? engine::fitBezier(m_data, options) : engine::fitBSpline(m_data, options);
    if (m_result.spec.points.empty()) {
        m_summary->setText(tr("Too few points to fit."));
        return;
    }
    QString text = tr("%1 control points instead of %2; largest deviation %3")
                       .arg(m_result.spec.points.size())
                       .arg(m_data.size())
                       .arg(m_result.maxDeviation, 0, 'g', 4);
    if (bezier)
        text += tr("; %1 corners").arg(m_result.corners);
    m_summary->setText(text);
}

}  // namespace curves::app
