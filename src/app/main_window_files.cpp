// MainWindow: the file workflow (new, open, save, recent files, examples, export, print).

#include "app/main_window.h"


#include "app/autosaver.h"
#include "app/background_work.h"
#include "app/export_dialog.h"
#include "app/project_loading.h"
#include "app/print_drawing.h"
#include "io/project_file.h"
#include "io/exporter.h"
#include "ui_main_window.h"
#include "view/curve_view.h"
#include "view/space_view.h"
#include "view/view_area.h"

#include <QCheckBox>
#include <QComboBox>
#include <QDir>
#include <QFile>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QPrintDialog>
#include <QPrintPreviewDialog>
#include <QPrintPreviewWidget>
#include <QToolBar>
#include <QPrinter>
#include <QPushButton>
#include <QSettings>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTimer>
#include <QVBoxLayout>

#include <algorithm>

namespace curves::app {

namespace {
constexpr int maxRecentFiles = 10;
const QString projectFilter = QCoreApplication::translate("MainWindow", "Curve Designer projects (*.curves)");
}  // namespace

void MainWindow::adopt(model::Project project, const QString& path, const QStringList& warnings)
{
    m_document.reset(std::move(project));
    m_path = path;
    m_area->forEachCanvas([this](view::CurveView& canvas) { canvas.setUnits(m_document.project().units); });
    updateTitle();
    updateStatus();
    updateActions();
    updateFileActions();
    // fit, and keep fitting while the window and its docks settle
    fitViewsUntilUserNavigates();
    QTimer::singleShot(0, this, [this] {
        m_area->forEachCanvas([](view::CurveView& canvas) { canvas.zoomToFit(); });
        if (view::SpaceView* space = m_area->spaceView())
            space->zoomToFit();
    });
    if (!warnings.isEmpty())
        statusBar()->showMessage(warnings.join(QStringLiteral("; ")), 8000);
}

void MainWindow::newDocument()
{
    QSettings settings;
    model::Project p;
    p.units = model::unitsFromName(settings.value(QStringLiteral("new/units"), QStringLiteral("mm")).toString())
                  .value_or(model::Units::Millimetres);
    m_untitledName.clear();
    adopt(std::move(p), QString(), {});
}

bool MainWindow::isBundledExample(const QString& path)
{
    // the installed examples (share/curvedesigner/examples beside the program or in the data
    // directories) and those of the source tree, which README's first command opens
    QStringList dirs = QStandardPaths::locateAll(QStandardPaths::GenericDataLocation, QStringLiteral("curvedesigner/examples"),
                                                 QStandardPaths::LocateDirectory);
    dirs << QCoreApplication::applicationDirPath() + QStringLiteral("/../share/curvedesigner/examples")
         << QStringLiteral(CURVES_EXAMPLES_SOURCE_DIR);
    const QString dir = QFileInfo(path).canonicalPath();
    return std::any_of(dirs.begin(), dirs.end(), [&dir](const QString& d) { return QFileInfo(d).canonicalFilePath() == dir; });
}

bool MainWindow::openFile(const QString& path)
{
    const QString name = QFileInfo(path).fileName();
    auto result = loadWithProgress(this, path, name);
    if (!result) {
        statusBar()->showMessage(tr("Opening %1 was cancelled; the drawing is as it was").arg(name), 6000);
        return false;
    }
    auto& loaded = *result;
    if (const auto* e = std::get_if<io::Error>(&loaded)) {
        QMessageBox box(QMessageBox::Warning, tr("Cannot open %1").arg(QFileInfo(path).fileName()), e->text(),
                        QMessageBox::Ok, this);
        box.setObjectName(QStringLiteral("openErrorBox"));
        box.exec();
        return false;
    }
    auto& project = std::get<io::LoadedProject>(loaded);
    addRecentFile(QFileInfo(path).absoluteFilePath());
    if (isBundledExample(path)) {  // never overwritten by Ctrl+S: saving asks where
        m_untitledName = QFileInfo(path).fileName();
        adopt(std::move(project.project), QString(), project.warnings);
        showExampleViews();
        statusBar()->showMessage(tr("%1 is a bundled example: it is open as an untitled copy, so Save asks where to keep it")
                                     .arg(m_untitledName), 8000);
        return true;
    }
    m_untitledName.clear();
    adopt(std::move(project.project), QFileInfo(path).absoluteFilePath(), project.warnings);
    return true;
}

bool MainWindow::openExample(const QString& resourcePath)
{
    QFile file(resourcePath);
    if (!file.open(QIODevice::ReadOnly))
        return false;
    auto loaded = io::readProject(file.readAll(), QFileInfo(resourcePath).fileName());
    if (!std::holds_alternative<io::LoadedProject>(loaded))
        return false;
    auto& project = std::get<io::LoadedProject>(loaded);
    m_untitledName = QFileInfo(resourcePath).fileName();  // an example is saved with Save As
    adopt(std::move(project.project), QString(), project.warnings);
    showExampleViews();
    return true;
}

void MainWindow::showExampleViews()
{
    // an example of space curves is there to be seen from every side
    const auto& curves = m_document.project().curves;
    if (std::any_of(curves.begin(), curves.end(), [](const model::CurveData& c) { return c.spec.dimension == 3; }))
        m_ui->actionFourViews->trigger();
}

void MainWindow::openDialog()
{
    if (!maybeSave())
        return;
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("files/lastDirectory"), QDir::homePath()).toString();
    const QString path = QFileDialog::getOpenFileName(this, tr("Open Project"), dir, projectFilter);
    if (path.isEmpty())
        return;
    settings.setValue(QStringLiteral("files/lastDirectory"), QFileInfo(path).absolutePath());
    openFile(path);
}

bool MainWindow::saveTo(const QString& path)
{
    // the document is copied here and written there: a large drawing does not freeze the window
    struct Outcome {
        std::optional<io::Error> backup, save;
    };
    const bool backup = backupOnSaveSetting();  // the previous version, as NAME.curves.bak
    const Outcome outcome = *runWithProgress<Outcome>(
        this, tr("Saving %1…").arg(QFileInfo(path).fileName()),
        [path, backup, project = m_document.project()] {
            Outcome o;
            if (backup)
                o.backup = io::backUpBeforeSave(path);
            if (!o.backup)
                o.save = io::saveProject(path, project);
            return o;
        },
        Cancel::NotOffered);  // a save is all or nothing already
    if (outcome.backup || outcome.save) {
        const QString advice = outcome.backup
            ? tr("The backup of the previous version could not be made, so nothing was saved. Free some space, or turn off backups in Preferences.")
            : tr("The file on disk was left as it was, and your changes are still open here. Free some space or choose another place with Save As.");
        QMessageBox box(QMessageBox::Warning, tr("Cannot save"),
                        tr("%1\n\n%2").arg((outcome.backup ? outcome.backup : outcome.save)->text(), advice), QMessageBox::Ok, this);
        box.setObjectName(QStringLiteral("saveErrorBox"));
        box.exec();
        return false;
    }
    m_path = QFileInfo(path).absoluteFilePath();
    m_untitledName.clear();
    m_document.undoStack().setClean();  // also ends merging (and removes the recovery entry)
    updateTitle();
    updateFileActions();
    addRecentFile(m_path);
    statusBar()->showMessage(tr("Saved %1").arg(QFileInfo(path).fileName()), 4000);
    return true;
}

void MainWindow::updateFileActions()
{
    m_ui->actionRevert->setEnabled(!m_path.isEmpty() && !m_document.undoStack().isClean());
}

bool MainWindow::isEmptyUntitled() const
{
    return m_path.isEmpty() && m_document.undoStack().isClean() && m_document.project().curves.empty();
}

void MainWindow::revertToSaved()
{
    if (m_path.isEmpty())
        return;
    if (!m_document.undoStack().isClean()) {
        QMessageBox box(QMessageBox::Warning, tr("Revert to Saved"),
                        tr("Throw away the changes since %1 was last saved? This cannot be undone.").arg(QFileInfo(m_path).fileName()),
                        QMessageBox::Cancel, this);
        box.setObjectName(QStringLiteral("revertBox"));
        box.addButton(tr("&Revert"), QMessageBox::DestructiveRole)->setObjectName(QStringLiteral("revertButton"));
        box.setDefaultButton(QMessageBox::Cancel);
        box.exec();
        if (box.clickedButton() == box.button(QMessageBox::Cancel) || box.clickedButton() == nullptr)
            return;
    }
    auto loaded = loadWithProgress(this, m_path, QFileInfo(m_path).fileName());
    if (!loaded)
        return;  // cancelled: the drawing is as it was
    if (const auto* e = std::get_if<io::Error>(&*loaded)) {
        QMessageBox::warning(this, tr("Cannot revert"), tr("%1\n\nThe drawing is left as it was.").arg(e->text()));
        return;
    }
    auto& project = std::get<io::LoadedProject>(*loaded);
    const QString path = m_path;
    adopt(std::move(project.project), path, project.warnings);
    statusBar()->showMessage(tr("Reverted to the saved %1").arg(QFileInfo(path).fileName()), 4000);
}

bool MainWindow::save()
{
    return m_path.isEmpty() ? saveAsDialog() : saveTo(m_path);
}

bool MainWindow::saveAsDialog()
{
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("files/lastDirectory"), QDir::homePath()).toString();
    const QString suggested = m_path.isEmpty() ? QDir(dir).filePath(m_untitledName.isEmpty() ? tr("untitled.curves") : m_untitledName) : m_path;
    QString path = QFileDialog::getSaveFileName(this, tr("Save Project As"), suggested, projectFilter);
    if (path.isEmpty())
        return false;
    if (QFileInfo(path).suffix().isEmpty())
        path += QStringLiteral(".curves");
    settings.setValue(QStringLiteral("files/lastDirectory"), QFileInfo(path).absolutePath());
    return saveTo(path);
}

bool MainWindow::maybeSave()
{
    if (m_document.undoStack().isClean())
        return true;
    QMessageBox box(QMessageBox::Warning, tr("Unsaved changes"),
                    tr("The drawing has changes that are not saved. Save them?"),
                    QMessageBox::Save | QMessageBox::Discard | QMessageBox::Cancel, this);
    box.setObjectName(QStringLiteral("saveChangesBox"));
    box.setDefaultButton(QMessageBox::Save);
    switch (box.exec()) {
    case QMessageBox::Save: return save();
    case QMessageBox::Discard: return true;
    default: return false;
    }
}

void MainWindow::exportDialog()
{
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("files/lastDirectory"), QDir::homePath()).toString();
    const QString base = m_path.isEmpty() ? QDir(dir).filePath(m_untitledName.isEmpty() ? tr("drawing") : QFileInfo(m_untitledName).completeBaseName())
                                          : m_path;
    ExportDialog dialog(m_document, m_selection->currentCurve(), base, shownView(), this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    const QString target = dialog.path(), name = QFileInfo(target).fileName();
    auto bytes = runWithProgress<std::variant<QByteArray, io::Error>>(
        this, tr("Exporting %1…").arg(name),
        [project = m_document.project(), target, options = dialog.options(), source = m_path] {
            return io::exportedBytes(project, target, options, source);
        });
    if (!bytes) {
        statusBar()->showMessage(tr("The export was cancelled; nothing was written"), 6000);
        return;
    }
    std::optional<io::Error> error;
    if (const auto* e = std::get_if<io::Error>(&*bytes))
        error = *e;
    else
        error = *runWithProgress<std::optional<io::Error>>(
            this, tr("Writing %1…").arg(name), [target, data = std::get<QByteArray>(*bytes)] { return io::writeFileAtomically(target, data); },
            Cancel::NotOffered);
    if (error)
        QMessageBox::warning(this, tr("Cannot export"), tr("%1\n\nNothing was written; an older file of that name is as it was.").arg(error->text()));
    else
        statusBar()->showMessage(tr("Exported %1").arg(name), 4000);
}

namespace {

PrintOptions savedPrintOptions()
{
    QSettings settings;
    return {settings.value(QStringLiteral("print/fitToPage"), false).toBool(), settings.value(QStringLiteral("print/ruler"), true).toBool()};
}

// The view to print: Top, Front, Right or Isometric, starting at the canvas's.
QComboBox* viewChooser(engine::StandardView shown)
{
    auto* box = new QComboBox;
    box->setObjectName(QStringLiteral("printView"));
    box->setToolTip(MainWindow::tr("The side the drawing is printed as seen from"));
    for (engine::StandardView v : engine::allStandardViews)
        box->addItem(MainWindow::tr("%1 view").arg(io::viewDisplayName(v)), int(v));
    box->setCurrentIndex(box->findData(int(shown)));
    return box;
}

void savePrintOptions(const PrintOptions& options)
{
    QSettings settings;
    settings.setValue(QStringLiteral("print/fitToPage"), options.fitToPage);
    settings.setValue(QStringLiteral("print/ruler"), options.ruler);
}

}  // namespace

QString MainWindow::displayName() const
{
    return m_path.isEmpty() ? m_untitledName : QFileInfo(m_path).fileName();
}

void MainWindow::printPreview()
{
    QPrinter printer(QPrinter::HighResolution);
    QPrintPreviewDialog preview(&printer, this);
    preview.setObjectName(QStringLiteral("printPreview"));
    PrintOptions options = savedPrintOptions();
    options.view = shownView();
    // true scale with a ruler unless asked otherwise: toggles on the preview's own toolbar
    if (auto* toolbar = preview.findChild<QToolBar*>()) {
        auto toggle = [&](const QString& text, const QString& tip, bool PrintOptions::*field) {
            QAction* a = toolbar->addAction(text);
            a->setCheckable(true);
            a->setChecked(options.*field);
            a->setToolTip(tip);
            connect(a, &QAction::toggled, &preview, [&options, &preview, field](bool on) {
                options.*field = on;
                savePrintOptions(options);
                if (auto* widget = preview.findChild<QPrintPreviewWidget*>())
                    widget->updatePreview();
            });
        };
        toggle(tr("Fit to Page"), tr("Scale the drawing to the page instead of printing it at true size (1:1)"), &PrintOptions::fitToPage);
        toggle(tr("Ruler"), tr("Print a calibration ruler at true size in the footer, to check the printer's scale"), &PrintOptions::ruler);
        auto* view = viewChooser(options.view);
        toolbar->addWidget(view);
        connect(view, &QComboBox::activated, &preview, [&options, &preview, view] {
            options.view = engine::StandardView(view->currentData().toInt());
            if (auto* widget = preview.findChild<QPrintPreviewWidget*>())
                widget->updatePreview();
        });
    }
    connect(&preview, &QPrintPreviewDialog::paintRequested, this,
            [this, &options](QPrinter* p) { printDrawing(*p, m_document.project(), displayName(), options); });
    preview.exec();
}

void MainWindow::print()
{
    QPrinter printer(QPrinter::HighResolution);
    QPrintDialog dialog(&printer, this);
    // the drawing's own options, on a tab of the print dialog
    PrintOptions options = savedPrintOptions();
    auto* tab = new QWidget;
    tab->setWindowTitle(tr("Drawing"));
    auto* fit = new QCheckBox(tr("Fit to page (otherwise at true size, 1:1)"), tab);
    fit->setObjectName(QStringLiteral("printFitToPage"));
    fit->setChecked(options.fitToPage);
    auto* ruler = new QCheckBox(tr("Calibration ruler in the footer"), tab);
    ruler->setObjectName(QStringLiteral("printRuler"));
    ruler->setChecked(options.ruler);
    auto* view = viewChooser(shownView());
    auto* layout = new QVBoxLayout(tab);
    layout->addWidget(fit);
    layout->addWidget(ruler);
    layout->addWidget(view);
    layout->addStretch();
    dialog.setOptionTabs({tab});
    if (dialog.exec() != QDialog::Accepted)
        return;
    options = {fit->isChecked(), ruler->isChecked(), engine::StandardView(view->currentData().toInt())};
    savePrintOptions(options);
    printDrawing(printer, m_document.project(), displayName(), options);
}

void MainWindow::addRecentFile(const QString& path)
{
    QSettings settings;
    QStringList files = settings.value(QStringLiteral("files/recent")).toStringList();
    files.removeAll(path);
    files.prepend(path);
    while (files.size() > maxRecentFiles)
        files.removeLast();
    settings.setValue(QStringLiteral("files/recent"), files);
    rebuildRecentMenu();
}

void MainWindow::rebuildRecentMenu()
{
    QMenu* menu = m_ui->menuOpenRecent;
    menu->clear();
    const QStringList files = QSettings().value(QStringLiteral("files/recent")).toStringList();
    for (int i = 0; i < files.size(); ++i) {
        const QString path = files[i];
        QAction* a = menu->addAction(QStringLiteral("&%1 %2").arg(i + 1).arg(QFileInfo(path).fileName()));
        a->setStatusTip(path);
        connect(a, &QAction::triggered, this, [this, path] {
            if (maybeSave())
                openFile(path);
        });
    }
    if (!files.isEmpty()) {
        menu->addSeparator();
        menu->addAction(tr("Clear Recent Files"), this, [this] {
            QSettings().remove(QStringLiteral("files/recent"));
            rebuildRecentMenu();
        });
    }
    menu->setEnabled(!files.isEmpty());
}

void MainWindow::buildExamplesMenu()
{
    const QDir examples(QStringLiteral(":/examples"));
    for (const QString& name : examples.entryList({QStringLiteral("*.curves")}, QDir::Files, QDir::Name)) {
        const QString path = examples.filePath(name);
        QFile f(path);
        QString title = name;
        if (f.open(QIODevice::ReadOnly))
            if (auto loaded = io::readProject(f.readAll(), name); std::holds_alternative<io::LoadedProject>(loaded))
                if (const QString t = std::get<io::LoadedProject>(loaded).project.title; !t.isEmpty())
                    title = t;
        QAction* a = m_ui->menuExamples->addAction(title);
        a->setStatusTip(tr("Open the example %1").arg(name));
        a->setData(path);
        connect(a, &QAction::triggered, this, [this, path] {
            if (maybeSave())
                openExample(path);
        });
    }
}

}  // namespace curves::app
