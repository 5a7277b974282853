// MainWindow: the shape commands of the Edit and Curve menus: Transform (Move, Rotate, Scale,
// Mirror, Flip), Duplicate, Split and Join. They act on the selection: several whole curves when
// more than one is selected (Curves panel, Ctrl+click), else the current curve's selected points,
// else the current curve.

#include "app/main_window.h"

#include "app/transform_dialog.h"
#include "engine/analysis.h"
#include "engine/bezier_nodes.h"
#include "model/drawing_bounds.h"
#include "model/kind_names.h"
#include "ui_main_window.h"
#include "view/curve_scene.h"

#include <QActionGroup>
#include <QMessageBox>
#include <QPushButton>
#include <QStatusBar>

#include <algorithm>

namespace curves::app {

namespace {

using engine::MapFit;
using engine::Vec3;

// Why a map would reshape or break a curve, in the user's words.
QString reshapeReason(const model::CurveData& c, MapFit fit)
{
    if (fit == MapFit::Breaks)
        return MainWindow::tr("%1 is a graph y(x): its x would no longer increase.").arg(c.name);
    if (engine::isGraphKind(c.spec.kind))
        return MainWindow::tr("%1 is a graph y(x): turned or sheared, the graph through the moved points is another curve.").arg(c.name);
    return MainWindow::tr("%1 has %2 knots, which are distances between its points: a non-uniform scale or a shear "
                          "changes them, so the spline through the moved points is not the moved spline.")
        .arg(c.name, model::parameterizationDisplayName(c.spec.parameterization).toLower());
}

}  // namespace

MainWindow::TransformTarget MainWindow::transformTarget() const
{
    TransformTarget target{m_selection->shapeTarget()};
    const auto spatial = [this](model::CurveId id) {
        const model::CurveData* c = m_document.curve(id);
        return c && c->spec.dimension == 3;
    };
    target.spatial = spatial(target.pointsOf) || std::any_of(target.curves.begin(), target.curves.end(), spatial);
    const engine::Box box = model::shapeTargetBox(m_document, target);
    target.centre = box.isEmpty() ? Vec3::Zero() : Vec3(0.5 * (box.min + box.max));
    return target;
}

void MainWindow::transformDialog(int mode)
{
    const TransformTarget target = transformTarget();
    if (target.curves.empty() && target.points.empty()) {
        statusBar()->showMessage(tr("Nothing to transform: select points or curves first"), 6000);
        return;
    }
    TransformDialog dialog(static_cast<TransformDialog::Mode>(mode), target.centre, target.spatial,
                           model::unitsName(m_document.project().units), this);
    if (dialog.exec() == QDialog::Accepted)
        applyTransform(dialog.map(), dialog.description());
}

void MainWindow::applyTransform(const engine::AffineMap& map, const QString& description)
{
    const TransformTarget target = transformTarget();
    if (target.pointsOf.isValid()) {
        if (m_editor.transformPoints(target.pointsOf, target.points, map, description))
            statusBar()->showMessage(tr("%1: %2 points").arg(description).arg(target.points.size()), 6000);
        return;
    }
    // curves the map does not suit are named, and the user chooses
    QStringList reasons;
    bool breaks = false;
    for (model::CurveId id : target.curves)
        if (const model::CurveData* c = m_document.curve(id); c && !c->locked)
            if (const MapFit fit = engine::mapFit(c->spec, map); fit != MapFit::Exact) {
                reasons << reshapeReason(*c, fit);
                breaks = breaks || fit == MapFit::Breaks;
            }
    auto reshaped = model::Editor::WhenReshaped::TransformPoints;
    if (!reasons.isEmpty()) {
        QMessageBox question(QMessageBox::Question, tr("Transform"), reasons.join(QLatin1Char('\n')), QMessageBox::Cancel, this);
        question.setObjectName(QStringLiteral("transformQuestion"));
        question.setInformativeText(breaks ? tr("Convert to Bézier first to keep the shape exactly, or leave such curves as they are.")
                                           : tr("Convert to Bézier first to keep the shape exactly, or move only the points and let "
                                                "the curve re-solve through them."));
        QPushButton* convert = question.addButton(tr("Convert to Bézier"), QMessageBox::AcceptRole);
        convert->setObjectName(QStringLiteral("convertButton"));
        QPushButton* points = question.addButton(breaks ? tr("Leave Them") : tr("Move Points Only"), QMessageBox::DestructiveRole);
        points->setObjectName(QStringLiteral("pointsOnlyButton"));
        question.setDefaultButton(convert);
        question.exec();
        if (question.clickedButton() == convert)
            reshaped = model::Editor::WhenReshaped::ConvertToBezier;
        else if (question.clickedButton() != points)
            return;
    }
    const model::CurveData* only = target.curves.size() == 1 ? m_document.curve(target.curves.front()) : nullptr;
    const QString text = only ? tr("%1: %2").arg(description, only->name) : tr("%1: %2 curves").arg(description).arg(target.curves.size());
    const model::Editor::TransformOutcome outcome = m_editor.transformCurves(target.curves, map, text, reshaped);
    QStringList notes;
    if (outcome.converted > 0)
        notes << tr("%1 converted to Bézier").arg(outcome.converted);
    if (outcome.skipped > 0)
        notes << tr("%1 left as it was (locked, or a graph the map would break)").arg(outcome.skipped);
    statusBar()->showMessage(notes.isEmpty() ? text : tr("%1 (%2)").arg(text, notes.join(QStringLiteral(", "))), 8000);
}

void MainWindow::flip(bool horizontally)
{
    const Vec3 centre = transformTarget().centre;
    applyTransform(engine::mirror(centre, centre + (horizontally ? Vec3::UnitY() : Vec3::UnitX()).eval()),
                   horizontally ? tr("Flip horizontally") : tr("Flip vertically"));
}

void MainWindow::duplicateSelection()
{
    std::vector<model::CurveId> ids = m_selection->curves();
    if (ids.empty() && m_selection->currentCurve().isValid())
        ids = {m_selection->currentCurve()};
    const double step = m_scene->gridStep();
    const std::vector<model::CurveId> made = m_editor.duplicateCurves(ids, Vec3(step, -step, 0.0));
    if (!made.empty())
        m_selection->selectCurves(made);
}

void MainWindow::reportSplit(const QString& name, const std::optional<model::Editor::SplitOutcome>& outcome)
{
    using Fidelity = engine::SplitResult::Fidelity;
    if (!outcome) {
        statusBar()->showMessage(tr("%1 cannot be cut there: pick a point inside it (not an end, nor a Bézier handle)").arg(name), 8000);
        return;
    }
    const model::CurveData* c = m_document.curve(outcome->parts.front());
    const QString what = outcome->parts.size() == 1 ? tr("Opened %1 at the cut").arg(name) : tr("Split %1 in two").arg(name);
    switch (outcome->fidelity) {
    case Fidelity::Exact: statusBar()->showMessage(tr("%1; the shape is kept exactly").arg(what), 8000); break;
    case Fidelity::ExactAsBezier:
        statusBar()->showMessage(tr("%1 as Bézier curves (a B-spline with uniform knots cannot end mid-span); the shape is kept exactly")
                                     .arg(what),
                                 8000);
        break;
    case Fidelity::EndsReshaped:
        statusBar()->showMessage(tr("%1; as a %2 each part re-solves near the cut, so the shape there differs a little")
                                     .arg(what, c ? model::kindDisplayName(c->spec.kind) : QString()),
                                 10000);
        break;
    }
    m_selection->selectCurves(outcome->parts);
}

void MainWindow::splitAtSelectedPoint()
{
    const model::CurveData* c = m_document.curve(m_selection->currentCurve());
    if (!c || m_selection->points().size() != 1) {
        statusBar()->showMessage(tr("Select the one point to split at, or right-click the curve where to cut it"), 6000);
        return;
    }
    const QString name = c->name;
    reportSplit(name, m_editor.splitAtPoint(c->id, m_selection->points().front()));
}

void MainWindow::joinSelectedCurves()
{
    const std::vector<model::CurveId>& chosen = m_selection->curves();
    if (chosen.size() != 2) {
        statusBar()->showMessage(tr("Select two curves to join: Ctrl+click them, or pick them in the Curves panel"), 6000);
        return;
    }
    QString why;
    if (!m_editor.joinCurves(chosen[0], chosen[1], &why))
        statusBar()->showMessage(tr("These curves cannot be joined: %1").arg(why), 8000);
}

void MainWindow::setSelectedNodeType(engine::NodeType type)
{
    const model::CurveData* c = m_document.curve(m_selection->currentCurve());
    if (!c)
        return;
    if (c->spec.kind != engine::CurveKind::Bezier) {
        statusBar()->showMessage(tr("Node types belong to Bézier curves: convert %1 to Bézier first").arg(c->name), 6000);
        return;
    }
    if (!m_editor.setNodeType(c->id, m_selection->points(), type))
        statusBar()->showMessage(tr("Select the nodes (or their handles) to change first"), 6000);
    updateActions();  // a refused change leaves the check marks as they were
}

void MainWindow::updateNodeTypeActions(const model::CurveData* c)
{
    const bool bezier = c && !c->locked && c->spec.kind == engine::CurveKind::Bezier && !m_selection->points().empty();
    m_ui->menuNodeType->setEnabled(bezier);
    // the selection's one type is checked; a mixed selection checks none
    std::optional<engine::NodeType> shared;
    bool mixed = false;
    if (bezier) {
        for (int i : m_selection->points()) {
            const engine::NodeType type = engine::nodeTypeAt(c->spec, engine::anchorOf(c->spec, i));
            mixed = mixed || (shared && *shared != type);
            shared = type;
        }
    }
    for (QAction* a : m_ui->menuNodeType->actions()) {
        a->setEnabled(bezier);
        a->setChecked(bezier && !mixed && shared && a->data().toInt() == static_cast<int>(*shared));
    }
}

void MainWindow::connectShapeActions()
{
    Ui::MainWindow& ui = *m_ui;
    const std::pair<QAction*, TransformDialog::Mode> dialogs[] = {
        {ui.actionMove, TransformDialog::Mode::Move},
        {ui.actionRotate, TransformDialog::Mode::Rotate},
        {ui.actionScale, TransformDialog::Mode::Scale},
        {ui.actionMirror, TransformDialog::Mode::Mirror},
    };
    for (const auto& [action, mode] : dialogs)
        connect(action, &QAction::triggered, this, [this, mode] { transformDialog(static_cast<int>(mode)); });
    connect(ui.actionFlipHorizontal, &QAction::triggered, this, [this] { flip(true); });
    connect(ui.actionFlipVertical, &QAction::triggered, this, [this] { flip(false); });
    connect(ui.actionDuplicate, &QAction::triggered, this, &MainWindow::duplicateSelection);
    connect(ui.actionSplit, &QAction::triggered, this, &MainWindow::splitAtSelectedPoint);
    connect(ui.actionJoin, &QAction::triggered, this, &MainWindow::joinSelectedCurves);
    auto* nodeTypes = new QActionGroup(this);
    nodeTypes->setExclusionPolicy(QActionGroup::ExclusionPolicy::ExclusiveOptional);  // none for a mixed selection
    const std::pair<QAction*, engine::NodeType> types[] = {{ui.actionNodeCorner, engine::NodeType::Corner},
                                                           {ui.actionNodeSmooth, engine::NodeType::Smooth},
                                                           {ui.actionNodeSymmetric, engine::NodeType::Symmetric}};
    for (const auto& [action, type] : types) {
        nodeTypes->addAction(action);
        action->setData(static_cast<int>(type));
        connect(action, &QAction::triggered, this, [this, type] { setSelectedNodeType(type); });
    }
    connect(m_selection.get(), &model::Selection::curvesSelectionChanged, this, &MainWindow::updateActions);
}

}  // namespace curves::app
