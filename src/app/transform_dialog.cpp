#include "app/transform_dialog.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QTabWidget>
#include <QVBoxLayout>

#include <cmath>
#include <numbers>

namespace curves::app {

namespace {

constexpr double fieldRange = 1e9;

QString number(double v)
{
    return QString::number(v, 'g', 10);
}

QString pointText(const engine::Vec3& p, bool spatial)
{
    return spatial ? QStringLiteral("(%1, %2, %3)").arg(number(p.x()), number(p.y()), number(p.z()))
                   : QStringLiteral("(%1, %2)").arg(number(p.x()), number(p.y()));
}

QWidget* row(std::initializer_list<QWidget*> widgets, QWidget* parent)
{
    auto* box = new QWidget(parent);
    auto* layout = new QHBoxLayout(box);
    layout->setContentsMargins(0, 0, 0, 0);
    for (QWidget* w : widgets)
        layout->addWidget(w);
    return box;
}

enum Pivot { SelectionCentre, Origin, TypedPoint };
enum MirrorLine { Horizontal, Vertical, ThroughPoints };

}  // namespace

TransformDialog::TransformDialog(Mode mode, const engine::Vec3& centre, bool spatial, const QString& unit, QWidget* parent)
    : QDialog(parent), m_centre(centre), m_spatial(spatial), m_unit(unit)
{
    setObjectName(QStringLiteral("transformDialog"));
    setWindowTitle(tr("Transform"));
    m_tabs = new QTabWidget(this);
    m_tabs->setObjectName(QStringLiteral("transformTabs"));
    m_tabs->addTab(buildMove(), tr("&Move"));
    m_tabs->addTab(buildRotate(), tr("&Rotate"));
    m_tabs->addTab(buildScale(), tr("&Scale"));
    m_tabs->addTab(buildMirror(), tr("M&irror"));
    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("transformProblem"));
    m_problem->setStyleSheet(QStringLiteral("color: #b00020"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Apply"));
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    auto* layout = new QVBoxLayout(this);
    layout->addWidget(m_tabs);
    layout->addWidget(m_problem);
    layout->addWidget(buttons);
    connect(m_tabs, &QTabWidget::currentChanged, this, &TransformDialog::updateState);
    for (QDoubleSpinBox* field : findChildren<QDoubleSpinBox*>())
        connect(field, &QDoubleSpinBox::valueChanged, this, &TransformDialog::updateState);
    for (QComboBox* choice : findChildren<QComboBox*>())
        connect(choice, &QComboBox::currentIndexChanged, this, &TransformDialog::updateState);
    connect(m_uniform, &QCheckBox::toggled, this, [this](bool on) {
        if (on)
            for (int i : {1, 2})
                m_factor[i]->setValue(m_factor[0]->value());
        updateState();
    });
    setMode(mode);
}

QDoubleSpinBox* TransformDialog::lengthField(const QString& name, double value)
{
    auto* field = new QDoubleSpinBox(this);
    field->setObjectName(name);
    field->setRange(-fieldRange, fieldRange);
    field->setDecimals(6);
    field->setValue(value);
    field->setSuffix(QStringLiteral(" ") + m_unit);
    field->setAccelerated(true);
    return field;
}

QComboBox* TransformDialog::pivotChoice(const QString& name)
{
    auto* choice = new QComboBox(this);
    choice->setObjectName(name);
    choice->addItem(tr("The selection's centre %1").arg(pointText(m_centre, m_spatial)));
    choice->addItem(tr("The origin"));
    choice->addItem(tr("A point:"));
    return choice;
}

QWidget* TransformDialog::buildMove()
{
    auto* page = new QWidget(this);
    auto* form = new QFormLayout(page);
    const char* names[3] = {"moveX", "moveY", "moveZ"};
    const QString labels[3] = {tr("By &x:"), tr("By &y:"), tr("By &z:")};
    for (int i = 0; i < 3; ++i) {
        m_move[i] = lengthField(QString::fromLatin1(names[i]), 0.0);
        if (i < 2 || m_spatial)
            form->addRow(labels[i], m_move[i]);
        else
            m_move[i]->hide();
    }
    return page;
}

QWidget* TransformDialog::buildRotate()
{
    auto* page = new QWidget(this);
    auto* form = new QFormLayout(page);
    m_angle = new QDoubleSpinBox(this);
    m_angle->setObjectName(QStringLiteral("rotateAngle"));
    m_angle->setRange(-3600.0, 3600.0);
    m_angle->setDecimals(6);
    m_angle->setSuffix(QStringLiteral("°"));
    m_angle->setValue(90.0);
    form->addRow(tr("&Angle (counter-clockwise):"), m_angle);
    m_axis = new QComboBox(this);
    m_axis->setObjectName(QStringLiteral("rotateAxis"));
    m_axis->addItem(tr("z (in the Top view's plane)"));
    m_axis->addItem(tr("y (in the Front view's plane)"));
    m_axis->addItem(tr("x (in the Right view's plane)"));
    if (m_spatial)
        form->addRow(tr("About the &axis:"), m_axis);
    else
        m_axis->hide();
    m_rotatePivot = pivotChoice(QStringLiteral("rotatePivot"));
    form->addRow(tr("&Through:"), m_rotatePivot);
    const char* names[3] = {"rotateAtX", "rotateAtY", "rotateAtZ"};
    for (int i = 0; i < 3; ++i)
        m_rotateAt[i] = lengthField(QString::fromLatin1(names[i]), m_centre[i]);
    m_rotateAt[2]->setVisible(m_spatial);
    form->addRow(QString(), row({m_rotateAt[0], m_rotateAt[1], m_rotateAt[2]}, page));
    return page;
}

QWidget* TransformDialog::buildScale()
{
    auto* page = new QWidget(this);
    auto* form = new QFormLayout(page);
    m_uniform = new QCheckBox(tr("&Uniform (the same factor on every axis)"), this);
    m_uniform->setObjectName(QStringLiteral("scaleUniform"));
    m_uniform->setChecked(true);
    form->addRow(m_uniform);
    const char* names[3] = {"scaleX", "scaleY", "scaleZ"};
    const QString labels[3] = {tr("Factor in &x:"), tr("Factor in &y:"), tr("Factor in &z:")};
    for (int i = 0; i < 3; ++i) {
        m_factor[i] = new QDoubleSpinBox(this);
        m_factor[i]->setObjectName(QString::fromLatin1(names[i]));
        m_factor[i]->setRange(-1e6, 1e6);
        m_factor[i]->setDecimals(6);
        m_factor[i]->setValue(2.0);
        if (i < 2 || m_spatial)
            form->addRow(labels[i], m_factor[i]);
        else
            m_factor[i]->hide();
    }
    m_scalePivot = pivotChoice(QStringLiteral("scalePivot"));
    form->addRow(tr("&About:"), m_scalePivot);
    const char* at[3] = {"scaleAtX", "scaleAtY", "scaleAtZ"};
    for (int i = 0; i < 3; ++i)
        m_scaleAt[i] = lengthField(QString::fromLatin1(at[i]), m_centre[i]);
    m_scaleAt[2]->setVisible(m_spatial);
    form->addRow(QString(), row({m_scaleAt[0], m_scaleAt[1], m_scaleAt[2]}, page));
    // uniform: y and z follow x
    connect(m_factor[0], &QDoubleSpinBox::valueChanged, this, [this](double v) {
        if (m_uniform->isChecked())
            for (int i : {1, 2})
                m_factor[i]->setValue(v);
    });
    return page;
}

QWidget* TransformDialog::buildMirror()
{
    auto* page = new QWidget(this);
    auto* form = new QFormLayout(page);
    m_mirrorLine = new QComboBox(this);
    m_mirrorLine->setObjectName(QStringLiteral("mirrorLine"));
    m_mirrorLine->addItem(tr("Horizontal, through the centre (flips top to bottom)"));
    m_mirrorLine->addItem(tr("Vertical, through the centre (flips left to right)"));
    m_mirrorLine->addItem(tr("Through two points:"));
    form->addRow(tr("&Line:"), m_mirrorLine);
    m_mirrorA[0] = lengthField(QStringLiteral("mirrorAX"), m_centre.x());
    m_mirrorA[1] = lengthField(QStringLiteral("mirrorAY"), m_centre.y());
    m_mirrorB[0] = lengthField(QStringLiteral("mirrorBX"), m_centre.x() + 1.0);
    m_mirrorB[1] = lengthField(QStringLiteral("mirrorBY"), m_centre.y() + 1.0);
    form->addRow(tr("From:"), row({m_mirrorA[0], m_mirrorA[1]}, page));
    form->addRow(tr("To:"), row({m_mirrorB[0], m_mirrorB[1]}, page));
    return page;
}

TransformDialog::Mode TransformDialog::mode() const
{
    return static_cast<Mode>(m_tabs->currentIndex());
}

void TransformDialog::setMode(Mode mode)
{
    m_tabs->setCurrentIndex(static_cast<int>(mode));
    updateState();
}

engine::Vec3 TransformDialog::pivot(const QComboBox* choice, QDoubleSpinBox* const* fields) const
{
    switch (choice->currentIndex()) {
    case SelectionCentre: return m_centre;
    case Origin: return engine::Vec3::Zero();
    default: return {fields[0]->value(), fields[1]->value(), m_spatial ? fields[2]->value() : 0.0};
    }
}

engine::AffineMap TransformDialog::map() const
{
    using engine::Vec3;
    switch (mode()) {
    case Mode::Move: return engine::translation(Vec3(m_move[0]->value(), m_move[1]->value(), m_spatial ? m_move[2]->value() : 0.0));
    case Mode::Rotate: {
        const Vec3 axes[3] = {Vec3::UnitZ(), Vec3::UnitY(), Vec3::UnitX()};
        return engine::rotation(m_angle->value() * std::numbers::pi / 180.0, pivot(m_rotatePivot, m_rotateAt),
                                axes[m_spatial ? m_axis->currentIndex() : 0]);
    }
    case Mode::Scale:
        return engine::scaling(Vec3(m_factor[0]->value(), m_factor[1]->value(), m_spatial ? m_factor[2]->value() : 1.0),
                               pivot(m_scalePivot, m_scaleAt));
    case Mode::Mirror:
        switch (m_mirrorLine->currentIndex()) {
        case Horizontal: return engine::mirror(m_centre, m_centre + Vec3::UnitX());
        case Vertical: return engine::mirror(m_centre, m_centre + Vec3::UnitY());
        default:
            return engine::mirror(Vec3(m_mirrorA[0]->value(), m_mirrorA[1]->value(), 0.0),
                                  Vec3(m_mirrorB[0]->value(), m_mirrorB[1]->value(), 0.0));
        }
    }
    return {};
}

QString TransformDialog::description() const
{
    switch (mode()) {
    case Mode::Move:
        return tr("Move by %1").arg(pointText({m_move[0]->value(), m_move[1]->value(), m_move[2]->value()}, m_spatial));
    case Mode::Rotate: {
        const QString about = pointText(pivot(m_rotatePivot, m_rotateAt), m_spatial);
        const char* axes[3] = {"z", "y", "x"};
        return m_spatial ? tr("Rotate by %1° about the %2 axis through %3").arg(number(m_angle->value()),
                                                                               QLatin1String(axes[m_axis->currentIndex()]), about)
                         : tr("Rotate by %1° about %2").arg(number(m_angle->value()), about);
    }
    case Mode::Scale: {
        const QString about = pointText(pivot(m_scalePivot, m_scaleAt), m_spatial);
        if (m_uniform->isChecked())
            return tr("Scale by %1 about %2").arg(number(m_factor[0]->value()), about);
        const QString factors = m_spatial ? QStringLiteral("%1 × %2 × %3").arg(number(m_factor[0]->value()), number(m_factor[1]->value()),
                                                                             number(m_factor[2]->value()))
                                          : QStringLiteral("%1 × %2").arg(number(m_factor[0]->value()), number(m_factor[1]->value()));
        return tr("Scale by %1 about %2").arg(factors, about);
    }
    case Mode::Mirror:
        switch (m_mirrorLine->currentIndex()) {
        case Horizontal: return tr("Flip vertically");
        case Vertical: return tr("Flip horizontally");
        default:
            return tr("Mirror in the line %1 – %2")
                .arg(pointText({m_mirrorA[0]->value(), m_mirrorA[1]->value(), 0.0}, false),
                     pointText({m_mirrorB[0]->value(), m_mirrorB[1]->value(), 0.0}, false));
        }
    }
    return {};
}

QString TransformDialog::problem() const
{
    if (mode() == Mode::Scale)
        for (int i = 0; i < (m_spatial ? 3 : 2); ++i)
            if (m_factor[i]->value() == 0.0)
                return tr("A factor of 0 would collapse the curve: give a factor other than 0.");
    if (mode() == Mode::Mirror && m_mirrorLine->currentIndex() == ThroughPoints &&
        m_mirrorA[0]->value() == m_mirrorB[0]->value() && m_mirrorA[1]->value() == m_mirrorB[1]->value())
        return tr("The two points are the same: they give no line to mirror in.");
    return {};
}

void TransformDialog::updateState()
{
    for (int i = 0; i < 3; ++i) {
        m_rotateAt[i]->setEnabled(m_rotatePivot->currentIndex() == TypedPoint);
        m_scaleAt[i]->setEnabled(m_scalePivot->currentIndex() == TypedPoint);
    }
    for (int i : {1, 2})
        m_factor[i]->setEnabled(!m_uniform->isChecked());
    for (int i = 0; i < 2; ++i) {
        m_mirrorA[i]->setEnabled(m_mirrorLine->currentIndex() == ThroughPoints);
        m_mirrorB[i]->setEnabled(m_mirrorLine->currentIndex() == ThroughPoints);
    }
    const QString why = problem();
    m_problem->setText(why);
    m_problem->setVisible(!why.isEmpty());
    if (auto* box = findChild<QDialogButtonBox*>())
        box->button(QDialogButtonBox::Ok)->setEnabled(why.isEmpty());
}

}  // namespace curves::app
