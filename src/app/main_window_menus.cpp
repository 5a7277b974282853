// MainWindow: actions, the Curve menus, the canvas context menu, the clipboard and small dialogs.

#include "app/main_window.h"

#include "app/autosaver.h"
#include "app/dialogs.h"
#include "app/preferences_dialog.h"
#include "app/shortcuts.h"
#include "io/project_reader.h"
#include "io/project_writer.h"
#include "engine/conversion.h"
#include "model/kind_names.h"
#include "model/macro_guard.h"
#include "ui_main_window.h"
#include "view/curve_scene.h"
#include "view/curve_view.h"
#include "view/view_area.h"

#include <QActionGroup>
#include <QDockWidget>
#include <QApplication>
#include <QClipboard>
#include <QInputDialog>
#include <QMenu>
#include <QMimeData>
#include <QStatusBar>

namespace curves::app {

namespace {
const QString mimeType = QStringLiteral("application/x-curve-designer");
}  // namespace

void MainWindow::connectActions()
{
    Ui::MainWindow& ui = *m_ui;
    using Key = QKeySequence;
    const std::pair<QAction*, QList<Key>> standard[] = {
        {ui.actionNew, standardKeys(Key::New, Key(Qt::CTRL | Qt::Key_N))},
        {ui.actionOpen, standardKeys(Key::Open, Key(Qt::CTRL | Qt::Key_O))},
        {ui.actionSave, standardKeys(Key::Save, Key(Qt::CTRL | Qt::Key_S))},
        {ui.actionSaveAs, standardKeys(Key::SaveAs, Key(Qt::CTRL | Qt::SHIFT | Qt::Key_S))},
        {ui.actionPrint, standardKeys(Key::Print, Key(Qt::CTRL | Qt::Key_P))},
        {ui.actionClose, standardKeys(Key::Close, Key(Qt::CTRL | Qt::Key_W))},
        {ui.actionQuit, standardKeys(Key::Quit, Key(Qt::CTRL | Qt::Key_Q))},
        {ui.actionUndo, standardKeys(Key::Undo, Key(Qt::CTRL | Qt::Key_Z))},
        {ui.actionRedo, standardKeys(Key::Redo, Key(Qt::CTRL | Qt::SHIFT | Qt::Key_Z)) + QList<Key>{Key(Qt::CTRL | Qt::Key_Y)}},
        {ui.actionCut, standardKeys(Key::Cut, Key(Qt::CTRL | Qt::Key_X))},
        {ui.actionCopy, standardKeys(Key::Copy, Key(Qt::CTRL | Qt::Key_C))},
        {ui.actionPaste, standardKeys(Key::Paste, Key(Qt::CTRL | Qt::Key_V))},
        {ui.actionDelete, standardKeys(Key::Delete, Key(Qt::Key_Delete)) + QList<Key>{Key(Qt::Key_Backspace)}},
        {ui.actionSelectAll, standardKeys(Key::SelectAll, Key(Qt::CTRL | Qt::Key_A))},
        {ui.actionZoomIn, standardKeys(Key::ZoomIn, Key(Qt::CTRL | Qt::Key_Plus)) + QList<Key>{Key(Qt::CTRL | Qt::Key_Equal)}},
        {ui.actionZoomOut, standardKeys(Key::ZoomOut, Key(Qt::CTRL | Qt::Key_Minus))},
        {ui.actionPreferences, standardKeys(Key::Preferences, Key(Qt::CTRL | Qt::Key_Comma))},
    };
    for (const auto& [action, keys] : standard) {
        QList<Key> unique;
        for (const Key& k : keys)
            if (!unique.contains(k))
                unique.append(k);
        action->setShortcuts(unique);
    }
    for (QAction* action : findChildren<QAction*>())
        nameShortcutInToolTip(action);

    // undo and redo follow the stack: enabled when there is something to undo, named after it
    QUndoStack& stack = m_document.undoStack();
    connect(ui.actionUndo, &QAction::triggered, &stack, &QUndoStack::undo);
    connect(ui.actionRedo, &QAction::triggered, &stack, &QUndoStack::redo);
    connect(&stack, &QUndoStack::canUndoChanged, ui.actionUndo, &QAction::setEnabled);
    connect(&stack, &QUndoStack::canRedoChanged, ui.actionRedo, &QAction::setEnabled);
    connect(&stack, &QUndoStack::undoTextChanged, ui.actionUndo, [undo = ui.actionUndo](const QString& text) {
        undo->setText(text.isEmpty() ? tr("&Undo") : tr("&Undo %1").arg(text));
    });
    connect(&stack, &QUndoStack::redoTextChanged, ui.actionRedo, [redo = ui.actionRedo](const QString& text) {
        redo->setText(text.isEmpty() ? tr("&Redo") : tr("&Redo %1").arg(text));
    });
    ui.actionUndo->setEnabled(stack.canUndo());
    ui.actionRedo->setEnabled(stack.canRedo());

    connect(ui.actionNew, &QAction::triggered, this, [this] {
        if (maybeSave())
            newDocument();
    });
    connect(ui.actionOpen, &QAction::triggered, this, &MainWindow::openDialog);
    connect(ui.actionSave, &QAction::triggered, this, &MainWindow::save);
    connect(ui.actionSaveAs, &QAction::triggered, this, &MainWindow::saveAsDialog);
    connect(ui.actionExport, &QAction::triggered, this, &MainWindow::exportDialog);
    connect(ui.actionImportPoints, &QAction::triggered, this, &MainWindow::importPointsDialog);
    connect(ui.actionImportSvg, &QAction::triggered, this, &MainWindow::importSvgDialog);
    connect(ui.actionImportDxf, &QAction::triggered, this, &MainWindow::importDxfDialog);
    connect(ui.actionFit, &QAction::triggered, this, &MainWindow::fitDialog);
    connect(ui.actionPrintPreview, &QAction::triggered, this, &MainWindow::printPreview);
    connect(ui.actionPrint, &QAction::triggered, this, &MainWindow::print);
    connect(ui.actionClose, &QAction::triggered, this, [this] {
        if (maybeSave())
            newDocument();
    });
    connect(ui.actionQuit, &QAction::triggered, this, &QWidget::close);
    connect(ui.actionCut, &QAction::triggered, this, [this] {
        copyCurrentCurve();
        m_editor.removeCurves({m_selection->currentCurve()});
    });
    connect(ui.actionCopy, &QAction::triggered, this, &MainWindow::copyCurrentCurve);
    connect(ui.actionPaste, &QAction::triggered, this, &MainWindow::pasteCurves);
    connect(ui.actionDelete, &QAction::triggered, this, &MainWindow::deleteSelection);
    connect(ui.actionSelectAll, &QAction::triggered, m_selection.get(), &model::Selection::selectAllPoints);
    connect(ui.actionPreferences, &QAction::triggered, this, [this] {
        if (PreferencesDialog(this).exec() == QDialog::Accepted) {
            m_autosaver->setIntervalSeconds(autosaveSecondsSetting());
            const double step = gridStepSetting();
            m_area->forEachCanvas([step](view::CurveView& canvas) { canvas.setFixedGridStep(step); });
        }
    });
    connect(ui.actionRevert, &QAction::triggered, this, &MainWindow::revertToSaved);
    connect(ui.actionRecover, &QAction::triggered, this, [this] { offerRecovery(true); });
    connectViewActions();
    connectShapeActions();
    connect(ui.actionClosed, &QAction::triggered, this, [this](bool on) { m_editor.setClosed(m_selection->currentCurve(), on); });
    connect(ui.actionConvertToBezier, &QAction::triggered, this,
            [this] { m_editor.convertKind(m_selection->currentCurve(), engine::CurveKind::Bezier); });
    connect(ui.actionReverse, &QAction::triggered, this, [this] { m_editor.reverse(m_selection->currentCurve()); });
    connect(ui.actionDeleteCurve, &QAction::triggered, this, [this] { m_editor.removeCurves(m_selection->curves()); });
    connect(ui.actionAbout, &QAction::triggered, this, [this] { showAbout(this); });
    connect(ui.actionShortcuts, &QAction::triggered, this, [this] { showShortcuts(this); });
    connect(ui.actionFileFormat, &QAction::triggered, this, [this] { showFileFormat(this); });
}

void MainWindow::connectCombScale()
{
    Ui::MainWindow& ui = *m_ui;
    // each view has its own scale (automatic: fitted to that view); the commands act on them all
    connect(ui.actionCombScaleAutomatic, &QAction::triggered, this, [this](bool on) {
        m_area->forEachScene([on](view::CurveScene& s) {
            if (on)
                s.setAutomaticCombScale();
            else
                s.setCombScale(s.combScale());  // keep the needles as they are, fixed
        });
    });
    connect(ui.actionCombLonger, &QAction::triggered, this,
            [this] { m_area->forEachScene([](view::CurveScene& s) { s.setCombScale(s.combScale() * 1.5); }); });
    connect(ui.actionCombShorter, &QAction::triggered, this,
            [this] { m_area->forEachScene([](view::CurveScene& s) { s.setCombScale(s.combScale() / 1.5); }); });
    connect(ui.actionCombScaleSet, &QAction::triggered, this, [this] {
        const QString unit = model::unitsName(m_document.project().units);
        bool ok = false;
        const double scale = QInputDialog::getDouble(
            this, tr("Comb Scale"), tr("Needle length = scale × curvature (scale in %1²):").arg(unit), m_scene->combScale(),
            1e-12, 1e12, 6, &ok, Qt::WindowFlags(), m_scene->combScale() / 10.0);
        if (ok)
            m_area->forEachScene([scale](view::CurveScene& s) { s.setCombScale(scale); });
    });
    connect(m_scene, &view::CurveScene::combScaleChanged, this, [this](double, bool automatic) {
        m_ui->actionCombScaleAutomatic->setChecked(automatic);
    });
    auto enable = [this](bool on) {
        for (QAction* a : m_ui->menuCombScale->actions())
            a->setEnabled(on);
    };
    connect(ui.actionCurvatureComb, &QAction::toggled, this, enable);
    enable(ui.actionCurvatureComb->isChecked());
}

void MainWindow::buildCurveMenus()
{
    auto* kinds = new QActionGroup(this);
    for (engine::CurveKind kind : engine::allCurveKinds) {
        const QString name = model::kindDisplayName(kind);
        QAction* create = m_ui->menuNewCurve->addAction(name);
        create->setObjectName(QStringLiteral("actionNew_%1").arg(QString::fromLatin1(engine::kindName(kind).data())));
        create->setStatusTip(tr("Start a new %1 curve: click on the canvas to place its points").arg(name));
        connect(create, &QAction::triggered, this, [this, kind] {
            m_area->forEachScene([kind](view::CurveScene& s) { s.setNewCurveKind(kind); });
            m_selection->setCurrentCurve(m_editor.addCurve(kind));
            m_ui->actionAddTool->trigger();  // checks it, and every view takes the Add tool
        });
        QAction* convert = m_ui->menuKind->addAction(name);
        convert->setCheckable(true);
        convert->setData(int(kind));
        kinds->addAction(convert);
        convert->setStatusTip(tr("Convert the current curve to a %1 curve").arg(name));
        connect(convert, &QAction::triggered, this, [this, kind] { m_editor.convertKind(m_selection->currentCurve(), kind); });
    }
}

void MainWindow::updateActions()
{
    const model::CurveData* c = m_document.curve(m_selection->currentCurve());
    const bool editable = c && !c->locked;
    m_ui->actionClosed->setEnabled(editable && !engine::isGraphKind(c->spec.kind));
    m_ui->actionClosed->setChecked(c && c->spec.closed);
    m_ui->actionConvertToBezier->setEnabled(editable && c->spec.kind != engine::CurveKind::Bezier);
    m_ui->actionReverse->setEnabled(editable && !engine::isGraphKind(c->spec.kind));
    m_ui->actionDeleteCurve->setEnabled(c != nullptr);
    m_ui->actionCut->setEnabled(c != nullptr);
    m_ui->actionCopy->setEnabled(c != nullptr);
    m_ui->menuKind->setEnabled(editable);
    for (QAction* a : m_ui->menuKind->actions())
        a->setChecked(c && a->data().toInt() == int(c->spec.kind));
    m_ui->actionSelectAll->setEnabled(c != nullptr);
    m_ui->actionDelete->setEnabled(c != nullptr);
    m_ui->menuTransform->setEnabled(c != nullptr);
    for (QAction* a : m_ui->menuTransform->actions())
        a->setEnabled(c != nullptr);
    m_ui->actionDuplicate->setEnabled(c != nullptr);
    m_ui->actionSplit->setEnabled(editable && m_selection->points().size() == 1);
    m_ui->actionJoin->setEnabled(m_selection->curves().size() == 2);
    updateNodeTypeActions(c);
}

void MainWindow::deleteSelection()
{
    if (!m_selection->points().empty())
        m_scene->deleteSelectedPoints();
    else
        m_editor.removeCurves({m_selection->currentCurve()});
}

void MainWindow::copyCurrentCurve()
{
    const model::CurveData* c = m_document.curve(m_selection->currentCurve());
    if (!c)
        return;
    model::Project clip;
    clip.units = m_document.project().units;
    clip.curves.push_back(*c);
    auto* mime = new QMimeData;
    const QByteArray json = io::writeProject(clip);
    mime->setData(mimeType, json);
    mime->setText(QString::fromUtf8(json));
    QApplication::clipboard()->setMimeData(mime);
    m_lastPasted.clear();  // the first paste of a new copy is one step away from the original
}

void MainWindow::pasteCurves()
{
    const QMimeData* mime = QApplication::clipboard()->mimeData();
    if (!mime)
        return;
    const QByteArray json = mime->hasFormat(mimeType) ? mime->data(mimeType) : mime->text().toUtf8();
    auto loaded = io::readProject(json, tr("the clipboard"));
    if (!std::holds_alternative<io::LoadedProject>(loaded)) {
        statusBar()->showMessage(tr("The clipboard holds no curves"), 4000);
        return;
    }
    // each paste of the same copy lands a grid step further right and down, as in drawing programs
    m_pasteCount = json == m_lastPasted ? m_pasteCount + 1 : 1;
    m_lastPasted = json;
    const double step = m_scene->gridStep() * m_pasteCount;
    const auto& curves = std::get<io::LoadedProject>(loaded).project.curves;
    const model::MacroGuard macro(m_document.undoStack(), curves.size() == 1 ? tr("Paste %1").arg(curves.front().name)
                                                                              : tr("Paste %1 curves").arg(curves.size()));
    model::CurveId last;
    for (model::CurveData c : curves) {
        c.id = {};
        c.name = m_editor.copyName(c.name);
        c.spec = engine::translatedSpec(std::move(c.spec), engine::Vec3(step, -step, 0.0));
        last = m_editor.addCurve(std::move(c));
    }
    if (last.isValid())
        m_selection->setCurrentCurve(last);
}

void MainWindow::showContextMenu(const QPoint& screenPos, model::CurveId curve, int point, int segment, double t)
{
    QMenu menu(this);
    const model::CurveData* c = m_document.curve(curve);
    if (c && point >= 0) {
        menu.addAction(m_ui->actionDelete);
        menu.addAction(m_ui->actionSelectAll);
        menu.addSeparator();
        QAction* split = menu.addAction(tr("Split at This Point"), this, [this, curve, point, name = c->name] {
            reportSplit(name, m_editor.splitAtPoint(curve, point));
        });
        split->setEnabled(!c->locked);
        menu.addMenu(m_ui->menuTransform);
        if (c->spec.kind == engine::CurveKind::Bezier)
            menu.addMenu(m_ui->menuNodeType);
        if (engine::takesGivenDirections(c->spec.kind)) {  // Hobby: the curve's direction here, kept or let go
            const bool given = std::size_t(point) < c->spec.tangents.size() && !c->spec.tangents[std::size_t(point)].isZero();
            QAction* direction = menu.addAction(given ? tr("Free the Direction Here") : tr("Fix the Direction Here"), this, [this, curve, point, given] {
                const engine::PiecewiseCurve* solved = m_document.solved(curve);
                if (given || !solved || solved->segmentCount() == 0) {
                    m_editor.setGivenDirection(curve, point, engine::Vec3::Zero());
                    return;
                }
                const int last = solved->segmentCount() - 1;
                m_editor.setGivenDirection(curve, point, point <= last ? solved->derivative(point, 0.0) : solved->derivative(last, 1.0));
            });
            direction->setObjectName(QStringLiteral("actionGivenDirection"));
            direction->setEnabled(!c->locked && (given || m_document.solved(curve)));
        }
    } else if (c) {
        QAction* insert = menu.addAction(tr("Insert Point Here"), this, [this, curve, segment, t] {
            if (auto index = m_editor.insertPointOnCurve(curve, segment, t))
                m_selection->selectPoints({*index});
        });
        insert->setEnabled(!c->locked && segment >= 0);
        QAction* split = menu.addAction(tr("Split Here"), this, [this, curve, segment, t, name = c->name] {
            reportSplit(name, m_editor.splitAtPlace(curve, segment, t));
        });
        split->setEnabled(!c->locked && segment >= 0);
        menu.addAction(m_ui->actionJoin);
        menu.addAction(m_ui->actionDuplicate);
        menu.addMenu(m_ui->menuTransform);
        menu.addMenu(m_ui->menuKind);
        menu.addAction(m_ui->actionClosed);
        menu.addAction(m_ui->actionConvertToBezier);
        menu.addAction(m_ui->actionReverse);
        menu.addAction(m_ui->actionContinuity);
        menu.addAction(m_ui->actionCompareKinds);
        menu.addAction(m_ui->actionCurvatureGraph);
        menu.addSeparator();
        menu.addAction(c->visible ? tr("Hide") : tr("Show"), this, [this, curve, c] { m_editor.setVisible(curve, !c->visible); });
        menu.addAction(c->locked ? tr("Unlock") : tr("Lock"), this, [this, curve, c] { m_editor.setLocked(curve, !c->locked); });
        menu.addAction(m_ui->actionDeleteCurve);
    } else {
        menu.addMenu(m_ui->menuNewCurve);
        menu.addAction(m_ui->actionPaste);
        menu.addSeparator();
        menu.addAction(m_ui->actionZoomToFit);
        menu.addAction(m_ui->actionActualSize);
    }
    menu.exec(screenPos);
}

}  // namespace curves::app
