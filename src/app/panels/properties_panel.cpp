#include "app/panels/properties_panel.h"

#include "model/curve_status.h"
#include "engine/continuity.h"
#include "engine/hobby.h"
#include "model/kind_names.h"
#include "ui_properties_panel.h"

#include <QColorDialog>
#include <QMessageBox>
#include <QPushButton>
#include <QSignalBlocker>
#include <QTimer>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace curves::app {

namespace {

using engine::CurveKind;
using engine::EndCondition;

// A number as the read-outs show it: 8 significant digits, no exponent for ordinary sizes.
QString number(double v)
{
    return QString::number(v, 'g', 8);
}

}  // namespace

PropertiesPanel::PropertiesPanel(model::Document& document, model::Editor& editor, model::Selection& selection,
                                 QWidget* parent)
    : QWidget(parent), m_document(document), m_editor(editor), m_selection(selection),
      m_ui(std::make_unique<Ui::PropertiesPanel>())
{
    m_ui->setupUi(this);
    for (CurveKind kind : engine::allCurveKinds)
        m_ui->kind->addItem(model::kindDisplayName(kind), int(kind));
    for (engine::Parameterization p : engine::allParameterizations)
        m_ui->knots->addItem(model::parameterizationDisplayName(p), int(p));
    // a hidden slope field keeps its room: the panel is as wide for a function spline (one
    // field) as for a 3-D curve (three), so the dock does not change with the document
    for (bool atEnd : {false, true})
        for (QDoubleSpinBox* box : slopeBoxes(atEnd)) {
            QSizePolicy policy = box->sizePolicy();
            policy.setRetainSizeWhenHidden(true);
            box->setSizePolicy(policy);
        }
    m_readoutTimer = new QTimer(this);
    m_readoutTimer->setSingleShot(true);
    m_readoutTimer->setInterval(readoutInterval);
    connect(m_readoutTimer, &QTimer::timeout, this, [this] {
        if (const model::CurveData* c = current(); c && m_document.solved(c->id))
            m_measures.measure(*m_document.solved(c->id));
        showReadouts();
    });
    connectEditors();

    using model::CurveChange;
    const model::CurveChanges formChanges = ~model::CurveChanges(CurveChange::Points);
    connect(&document, &model::Document::curveChanged, this, [this, formChanges](model::CurveId id, model::CurveChanges what) {
        if (id == m_selection.currentCurve() && (what & formChanges))
            refreshForm();
    });
    connect(&document, &model::Document::geometryChanged, this, [this](model::CurveId id, int first, int count) {
        if (id == m_selection.currentCurve())
            geometryChanged(first, count);
    });
    auto wholeCurve = [this] {
        m_measures.clear();
        refreshForm();
        geometryChanged(0, -1);
    };
    connect(&document, &model::Document::modelReset, this, wholeCurve);
    connect(&document, &model::Document::documentPropertiesChanged, this, [this] { showReadouts(); });
    connect(&selection, &model::Selection::currentCurveChanged, this, wholeCurve);
    wholeCurve();
}

PropertiesPanel::~PropertiesPanel() = default;

QSlider* PropertiesPanel::tensionSlider() const noexcept
{
    return m_ui->tensionSlider;
}

QDoubleSpinBox* PropertiesPanel::tensionSpin() const noexcept
{
    return m_ui->tensionSpin;
}

QLabel* PropertiesPanel::diagnostics() const noexcept
{
    return m_ui->diagnostics;
}

std::array<QDoubleSpinBox*, 3> PropertiesPanel::slopeBoxes(bool atEnd) const
{
    const Ui::PropertiesPanel& ui = *m_ui;
    return atEnd ? std::array{ui.endX, ui.endY, ui.endZ} : std::array{ui.startX, ui.startY, ui.startZ};
}

const model::CurveData* PropertiesPanel::current() const
{
    return m_document.curve(m_selection.currentCurve());
}

void PropertiesPanel::connectEditors()
{
    Ui::PropertiesPanel& ui = *m_ui;
    auto id = [this] { return m_selection.currentCurve(); };
    connect(ui.kind, &QComboBox::activated, this, [this, id](int i) { m_editor.convertKind(id(), CurveKind(m_ui->kind->itemData(i).toInt())); });
    connect(ui.closed, &QCheckBox::clicked, this, [this, id](bool on) { m_editor.setClosed(id(), on); });
    connect(ui.dimension, &QComboBox::activated, this, [this, id](int i) {
        if (i == 1 || confirmFlattening())
            m_editor.setDimension(id(), i == 1 ? 3 : 2);
        else
            refreshForm();  // back to 3-D in the form
    });
    connect(ui.knots, &QComboBox::activated, this, [this, id](int i) {
        m_editor.setParameterization(id(), engine::Parameterization(m_ui->knots->itemData(i).toInt()));
    });
    // a slider drag is one gesture: one undo step, the curve following live
    connect(ui.tensionSlider, &QSlider::sliderPressed, this, [this] { m_sliderGesture = m_editor.beginGesture(); });
    connect(ui.tensionSlider, &QSlider::sliderReleased, this, [this] { m_sliderGesture = 0; });
    connect(ui.tensionSlider, &QSlider::valueChanged, this, [this](int v) {
        commitTension(v / 100.0, m_ui->tensionSlider->isSliderDown() ? m_sliderGesture : 0);
    });
    connect(ui.tensionSpin, &QDoubleSpinBox::valueChanged, this, [this](double v) { commitTension(v, 0); });
    // a Hobby spline's tension is the selected points' (the form shows the first one's)
    connect(&m_selection, &model::Selection::pointsSelectionChanged, this, [this] {
        if (const model::CurveData* c = current(); c && engine::usesCurls(c->spec.kind))
            refreshForm();
    });
    for (bool atEnd : {false, true}) {
        connect(atEnd ? ui.endCondition : ui.startCondition, &QComboBox::activated, this, [this, atEnd] { commitEnd(atEnd); });
        for (QDoubleSpinBox* box : slopeBoxes(atEnd))
            connect(box, &QDoubleSpinBox::valueChanged, this, [this, atEnd] { commitEnd(atEnd); });
    }
    connect(ui.strokeColor, &QPushButton::clicked, this, [this, id] {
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
    connect(ui.strokeWidth, &QDoubleSpinBox::valueChanged, this, [this, id](double w) {
        if (const model::CurveData* c = current()) {
            model::CurveStyle s = c->style;
            s.width = w;
            m_editor.setStyle(id(), s);
        }
    });
}

bool PropertiesPanel::confirmFlattening()
{
    const model::CurveData* c = current();
    if (!c)
        return false;
    const engine::CurveSpec& s = c->spec;
    const auto off = [](const engine::Vec3& v) { return v.z() != 0.0; };
    const auto count = std::count_if(s.points.begin(), s.points.end(), off);
    if (count == 0 && std::none_of(s.tangents.begin(), s.tangents.end(), off) && !off(s.start.derivative) && !off(s.end.derivative))
        return true;  // already flat: nothing is lost
    double low = std::numeric_limits<double>::infinity(), high = -low;
    for (const engine::Vec3& p : s.points) {
        low = std::min(low, p.z());
        high = std::max(high, p.z());
    }
    QMessageBox box(QMessageBox::Question, tr("Flatten %1 to 2-D?").arg(c->name),
                    count > 0 ? (count == 1 ? tr("1 point of %1 lies off the plane z = 0 (z from %2 to %3). A 2-D curve has z = 0 "
                                                 "everywhere: it moves onto the plane. Undo brings it back.").arg(c->name)
                                            : tr("%1 points of %2 lie off the plane z = 0 (z from %3 to %4). A 2-D curve has z = 0 "
                                                 "everywhere: they move onto the plane. Undo brings them back.").arg(count).arg(c->name))
                                    .arg(low, 0, 'g', 6)
                                    .arg(high, 0, 'g', 6)
                              : tr("The tangents of %1 leave the plane z = 0. A 2-D curve has z = 0 everywhere: their z "
                                   "becomes 0. Undo brings it back.").arg(c->name),
                    QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("flattenQuestion"));
    QPushButton* flatten = box.addButton(tr("Flatten"), QMessageBox::AcceptRole);
    flatten->setObjectName(QStringLiteral("flattenButton"));
    box.setDefaultButton(QMessageBox::Cancel);
    box.exec();
    return box.clickedButton() == flatten;
}

void PropertiesPanel::commitEnd(bool atEnd)
{
    const model::CurveData* c = current();
    if (!c)
        return;
    const Ui::PropertiesPanel& ui = *m_ui;
    const std::array<QDoubleSpinBox*, 3> boxes = slopeBoxes(atEnd);
    EndCondition condition = atEnd ? c->spec.end : c->spec.start;
    if (engine::usesCurls(c->spec.kind)) {  // the first box is the end's curl
        condition.curl = boxes[0]->value();
        m_editor.setEndCondition(c->id, atEnd, condition);
        return;
    }
    condition.type = (atEnd ? ui.endCondition : ui.startCondition)->currentIndex() == 1 ? EndCondition::Type::Clamped
                                                                                       : EndCondition::Type::Natural;
    if (c->spec.kind == CurveKind::Function)
        condition.slope = boxes[0]->value();
    else
        condition.derivative = engine::Vec3(boxes[0]->value(), boxes[1]->value(), c->spec.dimension == 3 ? boxes[2]->value() : 0.0);
    m_editor.setEndCondition(c->id, atEnd, condition);
}

void PropertiesPanel::commitTension(double tension, quint64 gesture)
{
    const model::CurveData* c = current();
    if (!c)
        return;
    if (engine::usesCurls(c->spec.kind))
        m_editor.setPointTensions(c->id, m_selection.points(), tension, gesture);
    else
        m_editor.setTension(c->id, tension, gesture);
}

void PropertiesPanel::refreshForm()
{
    const model::CurveData* c = current();
    setEnabled(c != nullptr);
    if (!c)
        return;
    Ui::PropertiesPanel& ui = *m_ui;
    const QList<QWidget*> widgets = findChildren<QWidget*>();
    std::vector<std::unique_ptr<QSignalBlocker>> quiet;  // the form shows the document: no edits from it
    for (QWidget* w : widgets)
        quiet.push_back(std::make_unique<QSignalBlocker>(w));
    const engine::CurveSpec& s = c->spec;
    const bool editable = !c->locked;
    ui.kind->setCurrentIndex(ui.kind->findData(int(s.kind)));
    ui.kind->setEnabled(editable);
    ui.closed->setChecked(s.closed);
    ui.closed->setEnabled(editable && !engine::isGraphKind(s.kind));
    ui.dimension->setCurrentIndex(s.dimension == 3 ? 1 : 0);
    ui.dimension->setEnabled(editable && !engine::isGraphKind(s.kind));
    ui.knots->setCurrentIndex(ui.knots->findData(int(s.parameterization)));
    ui.knots->setEnabled(editable && engine::usesParameterization(s.kind));
    const bool cardinal = s.kind == CurveKind::Cardinal, hobby = engine::usesCurls(s.kind);
    // cardinal: one tension in [-1, 1]; Hobby: the selected points' (else all), from 3/4 up
    const std::vector<int>& chosen = m_selection.points();
    const double tension = hobby ? engine::hobbyTension(s, chosen.empty() ? 0 : std::size_t(chosen.front())) : s.tension;
    ui.tensionSlider->setRange(hobby ? 75 : -100, hobby ? 400 : 100);
    ui.tensionSpin->setRange(hobby ? engine::minimumHobbyTension : -1.0, hobby ? 10.0 : 1.0);
    if (!ui.tensionSlider->isSliderDown())
        ui.tensionSlider->setValue(int(std::lround(tension * 100)));
    ui.tensionSpin->setValue(tension);
    ui.tensionSlider->setEnabled(editable && (cardinal || hobby));
    ui.tensionSpin->setEnabled(editable && (cardinal || hobby));
    const QString tensionTip = !hobby ? tr("Cardinal tension: 0 is Catmull-Rom, 1 draws straight lines")
                               : chosen.empty() ? tr("Tension at every point (Hobby: 1 is the default; higher is tighter, at least 0.75)")
                                                : tr("Tension at the selected points (Hobby: 1 is the default; higher is tighter, at least 0.75)");
    ui.tensionSlider->setToolTip(tensionTip);
    ui.tensionSpin->setToolTip(tensionTip);
    ui.startLabel->setText(hobby ? tr("Start curl") : tr("Start"));
    ui.endLabel->setText(hobby ? tr("End curl") : tr("End"));
    ui.startCondition->setVisible(!hobby);
    ui.endCondition->setVisible(!hobby);
    if (hobby) {  // the start and end rows hold the curls: the first box each
        for (bool atEnd : {false, true}) {
            const EndCondition& ec = atEnd ? s.end : s.start;
            const std::array<QDoubleSpinBox*, 3> boxes = slopeBoxes(atEnd);
            for (int k = 0; k < 3; ++k)
                boxes[k]->setVisible(k == 0);
            boxes[0]->setRange(0.0, engine::maximumHobbyCurl);
            boxes[0]->setValue(ec.curl);
            boxes[0]->setEnabled(editable && !s.closed);
            boxes[0]->setToolTip(atEnd ? tr("Curl at the end: 1 bends the last segment like a circular arc, 0 straightens it")
                                       : tr("Curl at the start: 1 bends the first segment like a circular arc, 0 straightens it"));
        }
    }
    const bool ends = engine::usesEndConditions(s.kind) && !s.closed;
    for (bool atEnd : {false, true}) {
        if (hobby)
            break;
        const EndCondition& ec = atEnd ? s.end : s.start;
        QComboBox* condition = atEnd ? ui.endCondition : ui.startCondition;
        const std::array<QDoubleSpinBox*, 3> boxes = slopeBoxes(atEnd);
        condition->setCurrentIndex(ec.type == EndCondition::Type::Clamped ? 1 : 0);
        condition->setEnabled(editable && ends);
        const bool clamped = ends && ec.type == EndCondition::Type::Clamped;
        const int shown = s.kind == CurveKind::Function ? 1 : s.dimension;
        for (int k = 0; k < 3; ++k) {
            boxes[k]->setRange(-1e9, 1e9);
            boxes[k]->setVisible(k < shown);
            boxes[k]->setEnabled(editable && clamped);
            boxes[k]->setValue(s.kind == CurveKind::Function ? ec.slope : ec.derivative[k]);
            boxes[k]->setToolTip(s.kind == CurveKind::Function ? tr("Slope dy/dx") : tr("Derivative dP/du, component %1").arg(QChar(u'x' + k)));
        }
    }
    if (c->style.color != m_swatch) {
        m_swatch = c->style.color;
        ui.strokeColor->setStyleSheet(QStringLiteral("QPushButton { background: %1; border: 1px solid #777; min-width: 3em; min-height: 1.2em; }")
                                          .arg(m_swatch.name()));
    }
    ui.strokeColor->setEnabled(editable);
    ui.strokeWidth->setValue(c->style.width);
    ui.strokeWidth->setEnabled(editable);
}

void PropertiesPanel::geometryChanged(int firstSegment, int count)
{
    const model::CurveData* c = current();
    const engine::PiecewiseCurve* curve = c ? m_document.solved(c->id) : nullptr;
    showStatus();
    if (!curve) {
        m_measures.clear();
        showReadouts();
        return;
    }
    const bool whole = count < 0 || count >= curve->segmentCount() || curve->segmentCount() != m_measures.segmentCount();
    const int changed = whole ? curve->segmentCount() : count;
    if (changed > liveReadoutSegments) {
        if (!m_readoutTimer->isActive())  // at most every readoutInterval while it changes
            m_readoutTimer->start();
        return;
    }
    if (whole)
        m_measures.measure(*curve);
    else
        m_measures.update(*curve, {firstSegment, count});
    showReadouts();
}

void PropertiesPanel::showReadouts()
{
    Ui::PropertiesPanel& ui = *m_ui;
    const model::CurveData* c = current();
    const engine::PiecewiseCurve* curve = c ? m_document.solved(c->id) : nullptr;
    ui.segments->setText(c ? QString::number(engine::segmentCountFor(c->spec)) : QString());
    if (!curve || m_measures.box().isEmpty()) {
        ui.length->setText(QStringLiteral("–"));
        ui.bounds->setText(QStringLiteral("–"));
        ui.curvature->setText(QStringLiteral("–"));
        ui.continuity->setText(QStringLiteral("–"));
        return;
    }
    const QString unit = model::unitsName(m_document.project().units);
    ui.length->setText(QStringLiteral("%1 %2").arg(number(m_measures.length()), unit));
    const engine::Box& b = m_measures.box();
    QString bounds = tr("x %1 … %2, y %3 … %4").arg(number(b.min.x()), number(b.max.x()), number(b.min.y()), number(b.max.y()));
    if (c->spec.dimension == 3)
        bounds += tr(", z %1 … %2").arg(number(b.min.z()), number(b.max.z()));
    ui.bounds->setText(bounds + QLatin1Char(' ') + unit);
    // per unit length: 1/mm; torsion only where a curve can leave its plane
    const engine::CurvatureExtremes& e = m_measures.extremes();
    QString curvature = tr("max κ %1 /%2").arg(number(e.maxCurvature), unit);
    if (c->spec.dimension == 3)
        curvature += tr(", max τ %1 /%2").arg(number(e.maxTorsion), unit);
    ui.curvature->setText(curvature);
    ui.continuity->setText(continuityText(engine::joints(*curve)));
}

QString PropertiesPanel::continuityText(const std::vector<engine::Joint>& joints)
{
    if (joints.empty())
        return tr("none (one segment)");
    using Level = engine::Joint::Level;
    int count[4] = {0, 0, 0, 0};
    double worstJump = 0.0, worstKink = 0.0;
    const engine::Joint* kink = nullptr;
    for (const engine::Joint& j : joints) {
        ++count[int(j.level)];
        if (j.level == Level::G1)
            worstJump = std::max(worstJump, j.curvatureJump);
        if (j.level <= Level::G0 && (!kink || j.angle > worstKink)) {
            kink = &j;
            worstKink = j.angle;
        }
    }
    QStringList parts;
    if (count[int(Level::G2)] > 0)
        parts << tr("G2 at %1").arg(count[int(Level::G2)]);
    if (count[int(Level::G1)] > 0)
        parts << tr("G1 at %1 (curvature jumps up to %2 %)").arg(count[int(Level::G1)]).arg(100.0 * worstJump, 0, 'g', 3);
    if (count[int(Level::G0)] + count[int(Level::None)] > 0)
        parts << tr("G0 at %1 (a kink of up to %2° between segments %3 and %4)")
                     .arg(count[int(Level::G0)] + count[int(Level::None)])
                     .arg(worstKink * 180.0 / std::numbers::pi, 0, 'f', 2)
                     .arg(kink->before)
                     .arg(kink->after);  // numbered from 0, as the Points table and the Equations
    return parts.join(QStringLiteral(", "));
}

void PropertiesPanel::showStatus()
{
    const model::CurveData* c = current();
    const model::CurveStatus status = c ? model::curveStatus(m_document, c->id) : model::CurveStatus{};
    const engine::PiecewiseCurve* curve = c ? m_document.solved(c->id) : nullptr;
    QStringList notes;
    if (status.kind == model::CurveStatus::Kind::Invalid)
        notes << tr("Cannot be drawn: %1").arg(status.text);
    else if (status.kind == model::CurveStatus::Kind::Incomplete)
        notes << status.text;
    if (curve)
        for (const std::string& w : curve->warnings())
            notes << QString::fromStdString(w);
    QLabel* label = m_ui->diagnostics;
    label->setText(notes.join(QLatin1Char('\n')));
    label->setVisible(!notes.isEmpty());
    if (int(status.kind) != m_statusKind) {  // red for a problem, plain for a hint, amber for advice
        m_statusKind = int(status.kind);
        const char* color = status.kind == model::CurveStatus::Kind::Invalid ? "#c62828"
                            : status.kind == model::CurveStatus::Kind::Incomplete ? "palette(text)" : "#8a6d00";
        label->setStyleSheet(QStringLiteral("color: %1;").arg(QLatin1String(color)));
    }
}

}  // namespace curves::app
