#include "app/panels/properties_panel.h"

#include "engine/analysis.h"
#include "model/curve_status.h"
#include "model/kind_names.h"

#include <QCheckBox>
#include <QColorDialog>
#include <QComboBox>
#include <QDoubleSpinBox>
#include <QFormLayout>
#include <QHBoxLayout>
#include <QLabel>
#include <QPushButton>
#include <QSlider>
#include <QTimer>

#include <cmath>

namespace curves::app {

namespace {

using engine::CurveKind;
using engine::EndCondition;

QDoubleSpinBox* numberBox(double lo, double hi, int decimals, QWidget* parent)
{
    auto* box = new QDoubleSpinBox(parent);
    box->setRange(lo, hi);
    box->setDecimals(decimals);
    box->setKeyboardTracking(false);
    return box;
}

QString swatchStyle(const QColor& c)
{
    return QStringLiteral("QPushButton { background: %1; border: 1px solid #777; min-width: 3em; min-height: 1.2em; }").arg(c.name());
}

}  // namespace

PropertiesPanel::PropertiesPanel(model::Document& document, model::Editor& editor, model::Selection& selection,
                                 QWidget* parent)
    : QWidget(parent), m_document(document), m_editor(editor), m_selection(selection)
{
    build();
    m_readoutTimer = new QTimer(this);
    m_readoutTimer->setSingleShot(true);
    m_readoutTimer->setInterval(200);  // arc length and bounds are O(n): not while a drag goes on
    connect(m_readoutTimer, &QTimer::timeout, this, &PropertiesPanel::refreshReadouts);
    auto mine = [this](model::CurveId id) {
        if (id == m_selection.currentCurve())
            refresh();
    };
    connect(&document, &model::Document::curveChanged, this, mine);
    connect(&document, &model::Document::geometryChanged, this, mine);  // also follows every point move
    connect(&document, &model::Document::pointsInserted, this, mine);
    connect(&document, &model::Document::pointsRemoved, this, mine);
    connect(&document, &model::Document::modelReset, this, &PropertiesPanel::refresh);
    connect(&document, &model::Document::documentPropertiesChanged, this, &PropertiesPanel::refresh);
    connect(&selection, &model::Selection::currentCurveChanged, this, &PropertiesPanel::refresh);
    refresh();
}

const model::CurveData* PropertiesPanel::current() const
{
    return m_document.curve(m_selection.currentCurve());
}

void PropertiesPanel::build()
{
    auto* form = new QFormLayout(this);
    form->setFieldGrowthPolicy(QFormLayout::AllNonFixedFieldsGrow);
    m_kind = new QComboBox(this);
    m_kind->setObjectName(QStringLiteral("kind"));
    for (CurveKind kind : engine::allCurveKinds)
        m_kind->addItem(model::kindDisplayName(kind), int(kind));
    m_kind->setToolTip(tr("The curve's kind; changing it converts the curve (to Bézier exactly)"));
    form->addRow(tr("Kind"), m_kind);
    m_closed = new QCheckBox(tr("Closed"), this);
    m_dimension = new QComboBox(this);
    m_dimension->addItems({tr("2-D"), tr("3-D")});
    auto* shape = new QHBoxLayout;
    shape->addWidget(m_closed);
    shape->addWidget(m_dimension);
    form->addRow(tr("Shape"), shape);
    m_parameterization = new QComboBox(this);
    for (engine::Parameterization p : engine::allParameterizations)
        m_parameterization->addItem(model::parameterizationDisplayName(p), int(p));
    m_parameterization->setToolTip(tr("Knot spacing: uniform, chordal (distance) or centripetal (its square root: no cusps)"));
    form->addRow(tr("Knots"), m_parameterization);
    m_tensionSlider = new QSlider(Qt::Horizontal, this);
    m_tensionSlider->setObjectName(QStringLiteral("tensionSlider"));
    m_tensionSlider->setRange(-100, 100);
    m_tensionSpin = numberBox(-1, 1, 2, this);
    m_tensionSpin->setObjectName(QStringLiteral("tensionSpin"));
    m_tensionSpin->setSingleStep(0.05);
    auto* tension = new QHBoxLayout;
    tension->addWidget(m_tensionSlider, 1);
    tension->addWidget(m_tensionSpin);
    form->addRow(tr("Tension"), tension);
    for (EndEditor* e : {&m_start, &m_end}) {
        e->condition = new QComboBox(this);
        e->condition->addItems({tr("Natural"), tr("Clamped")});
        auto* row = new QHBoxLayout;
        row->addWidget(e->condition);
        for (auto*& box : e->slope) {
            box = numberBox(-1e9, 1e9, 4, this);
            row->addWidget(box);
        }
        form->addRow(e == &m_start ? tr("Start") : tr("End"), row);
        const bool atEnd = e == &m_end;
        connect(e->condition, &QComboBox::activated, this, [this, atEnd] { commitEnd(atEnd); });
        for (auto* box : e->slope)
            connect(box, &QDoubleSpinBox::valueChanged, this, [this, atEnd] { commitEnd(atEnd); });
    }
    m_color = new QPushButton(this);
    m_color->setObjectName(QStringLiteral("strokeColor"));
    m_width = numberBox(0.001, 1000, 3, this);
    m_width->setObjectName(QStringLiteral("strokeWidth"));
    m_width->setSingleStep(0.05);
    auto* style = new QHBoxLayout;
    style->addWidget(m_color);
    style->addWidget(m_width, 1);
    form->addRow(tr("Stroke"), style);
    m_segments = new QLabel(this);
    m_length = new QLabel(this);
    m_bounds = new QLabel(this);
    m_bounds->setTextInteractionFlags(Qt::TextSelectableByMouse);
    m_length->setTextInteractionFlags(Qt::TextSelectableByMouse);
    form->addRow(tr("Segments"), m_segments);
    form->addRow(tr("Length"), m_length);
    form->addRow(tr("Bounds"), m_bounds);
    m_problem = new QLabel(this);
    m_problem->setObjectName(QStringLiteral("diagnostics"));
    m_problem->setWordWrap(true);
    m_problem->setStyleSheet(QStringLiteral("color: #c62828;"));
    form->addRow(m_problem);

    auto id = [this] { return m_selection.currentCurve(); };
    connect(m_kind, &QComboBox::activated, this, [this, id](int i) { m_editor.convertKind(id(), CurveKind(m_kind->itemData(i).toInt())); });
    connect(m_closed, &QCheckBox::clicked, this, [this, id](bool on) { m_editor.setClosed(id(), on); });
    connect(m_dimension, &QComboBox::activated, this, [this, id](int i) { m_editor.setDimension(id(), i == 1 ? 3 : 2); });
    connect(m_parameterization, &QComboBox::activated, this, [this, id](int i) {
        m_editor.setParameterization(id(), engine::Parameterization(m_parameterization->itemData(i).toInt()));
    });
    // a slider drag is one gesture: one undo step, the curve following live
    connect(m_tensionSlider, &QSlider::sliderPressed, this, [this] { m_sliderGesture = m_editor.beginGesture(); });
    connect(m_tensionSlider, &QSlider::sliderReleased, this, [this] { m_sliderGesture = 0; });
    connect(m_tensionSlider, &QSlider::valueChanged, this, [this, id](int v) {
        m_editor.setTension(id(), v / 100.0, m_tensionSlider->isSliderDown() ? m_sliderGesture : 0);
    });
    connect(m_tensionSpin, &QDoubleSpinBox::valueChanged, this, [this, id](double v) { m_editor.setTension(id(), v); });
    connect(m_color, &QPushButton::clicked, this, [this, id] {
        const model::CurveData* c = current();
        if (!c)
            return;
        const QColor chosen = QColorDialog::getColor(c->style.color, this, tr("Stroke colour of %1").arg(c->name));
        if (chosen.isValid()) {
            model::CurveStyle s = c->style;
            s.color = chosen;
            m_editor.setStyle(id(), s);
        }
    });
    connect(m_width, &QDoubleSpinBox::valueChanged, this, [this, id](double w) {
        if (const model::CurveData* c = current()) {
            model::CurveStyle s = c->style;
            s.width = w;
            m_editor.setStyle(id(), s);
        }
    });
}

void PropertiesPanel::commitEnd(bool atEnd)
{
    const model::CurveData* c = current();
    if (!c)
        return;
    const EndEditor& e = atEnd ? m_end : m_start;
    EndCondition condition = atEnd ? c->spec.end : c->spec.start;
    condition.type = e.condition->currentIndex() == 1 ? EndCondition::Type::Clamped : EndCondition::Type::Natural;
    if (c->spec.kind == CurveKind::Function)
        condition.slope = e.slope[0]->value();
    else
        condition.derivative = engine::Vec3(e.slope[0]->value(), e.slope[1]->value(), c->spec.dimension == 3 ? e.slope[2]->value() : 0.0);
    m_editor.setEndCondition(c->id, atEnd, condition);
}

void PropertiesPanel::refresh()
{
    const model::CurveData* c = current();
    setEnabled(c != nullptr);
    const QList<QWidget*> widgets = findChildren<QWidget*>();
    for (QWidget* w : widgets)
        w->blockSignals(true);
    if (c) {
        const engine::CurveSpec& s = c->spec;
        const bool editable = !c->locked;
        m_kind->setCurrentIndex(m_kind->findData(int(s.kind)));
        m_closed->setChecked(s.closed);
        m_closed->setEnabled(editable && !engine::isGraphKind(s.kind));
        m_dimension->setCurrentIndex(s.dimension == 3 ? 1 : 0);
        m_dimension->setEnabled(editable && !engine::isGraphKind(s.kind));
        m_parameterization->setCurrentIndex(m_parameterization->findData(int(s.parameterization)));
        m_parameterization->setEnabled(editable && engine::usesParameterization(s.kind));
        const bool cardinal = s.kind == CurveKind::Cardinal;
        if (!m_tensionSlider->isSliderDown())
            m_tensionSlider->setValue(int(std::lround(s.tension * 100)));
        m_tensionSpin->setValue(s.tension);
        m_tensionSlider->setEnabled(editable && cardinal);
        m_tensionSpin->setEnabled(editable && cardinal);
        const bool ends = engine::usesEndConditions(s.kind) && !s.closed;
        for (const EndEditor* e : {&m_start, &m_end}) {
            const EndCondition& ec = e == &m_start ? s.start : s.end;
            e->condition->setCurrentIndex(ec.type == EndCondition::Type::Clamped ? 1 : 0);
            e->condition->setEnabled(editable && ends);
            const bool clamped = ends && ec.type == EndCondition::Type::Clamped;
            const int boxes = s.kind == CurveKind::Function ? 1 : s.dimension;
            for (int k = 0; k < 3; ++k) {
                e->slope[k]->setVisible(k < boxes);
                e->slope[k]->setEnabled(editable && clamped);
                e->slope[k]->setValue(s.kind == CurveKind::Function ? ec.slope : ec.derivative[k]);
                e->slope[k]->setToolTip(s.kind == CurveKind::Function ? tr("Slope dy/dx") : tr("Derivative dP/du, component %1").arg(QChar(u'x' + k)));
            }
        }
        m_color->setStyleSheet(swatchStyle(c->style.color));
        m_color->setEnabled(editable);
        m_width->setValue(c->style.width);
        m_width->setEnabled(editable);
        m_segments->setText(QString::number(engine::segmentCountFor(s)));
        const model::CurveStatus status = model::curveStatus(m_document, c->id);
        const engine::PiecewiseCurve* curve = m_document.solved(c->id);
        QStringList notes;
        if (status.kind == model::CurveStatus::Kind::Invalid)
            notes << tr("Cannot be drawn: %1").arg(status.text);
        else if (status.kind == model::CurveStatus::Kind::Incomplete)
            notes << status.text;
        if (curve)
            for (const std::string& w : curve->warnings())
                notes << QString::fromStdString(w);
        m_problem->setText(notes.join(QLatin1Char('\n')));
        const char* color = status.kind == model::CurveStatus::Kind::Invalid ? "#c62828" : status.kind == model::CurveStatus::Kind::Incomplete ? "#444" : "#8a6d00";
        m_problem->setStyleSheet(QStringLiteral("color: %1;").arg(QLatin1String(color)));
        m_problem->setVisible(!notes.isEmpty());
    }
    for (QWidget* w : widgets)
        w->blockSignals(false);
    m_readoutTimer->start();
}

void PropertiesPanel::refreshReadouts()
{
    const model::CurveData* c = current();
    const engine::PiecewiseCurve* curve = c ? m_document.solved(c->id) : nullptr;
    if (!curve) {
        m_length->setText(QStringLiteral("–"));
        m_bounds->setText(QStringLiteral("–"));
        return;
    }
    const QString unit = model::unitsName(m_document.project().units);
    m_length->setText(QStringLiteral("%1 %2").arg(engine::arcLength(*curve), 0, 'g', 8).arg(unit));
    const engine::Box b = engine::boundingBox(*curve);
    m_bounds->setText(tr("x %1 … %2, y %3 … %4 %5")
                          .arg(b.min.x(), 0, 'g', 6).arg(b.max.x(), 0, 'g', 6)
                          .arg(b.min.y(), 0, 'g', 6).arg(b.max.y(), 0, 'g', 6).arg(unit));
}

}  // namespace curves::app
