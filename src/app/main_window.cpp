#include "app/main_window.h"

#include "app/autosaver.h"
#include "app/panels/curvature_panel.h"
#include "app/panels/curves_panel.h"
#include "app/panels/equations_panel.h"
#include "app/panels/points_panel.h"
#include "app/panels/properties_panel.h"
#include "engine/view_orientation.h"
#include "model/curve_status.h"
#include "ui_main_window.h"
#include "view/curve_scene.h"
#include "view/curve_view.h"
#include "view/view_area.h"

#include <QCloseEvent>
#include <QDockWidget>
#include <QFileInfo>
#include <QLabel>
#include <QMimeData>
#include <QSettings>
#include <QStatusBar>
#include <QTimer>
#include <QUndoView>

// Resources live in the static library: register them (a macro that must stand outside namespaces).
static void initResources()
{
    Q_INIT_RESOURCE(curvedesigner);
}

namespace curves::app {

MainWindow::MainWindow(QWidget* parent)
    : QMainWindow(parent), m_ui(std::make_unique<Ui::MainWindow>()),
      m_selection(std::make_unique<model::Selection>(m_document))
{
    initResources();
    m_ui->setupUi(this);
    buildViews();
    delete m_ui->centralwidget;
    m_ui->centralwidget = nullptr;
    buildDocks();
    buildStatusBar();
    connectActions();
    buildCurveMenus();
    buildExamplesMenu();
    readSettings();
    rebuildRecentMenu();
    m_autosaver = new Autosaver(m_document, [this] { return io::RecoveryInfo{m_path, m_untitledName}; }, io::defaultRecoveryStore(), this);
    m_autosaver->setIntervalSeconds(autosaveSecondsSetting());
    connect(m_autosaver, &Autosaver::written, this, [this](const QString& error) {
        if (!error.isEmpty())
            statusBar()->showMessage(tr("Autosave failed: %1. Your changes are still open here; save them to keep them.").arg(error), 10000);
    });
    connect(&m_document.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateTitle);
    connect(&m_document.undoStack(), &QUndoStack::cleanChanged, this, &MainWindow::updateFileActions);
    connect(&m_document, &model::Document::modelReset, this, &MainWindow::updateTitle);
    connect(&m_document, &model::Document::documentPropertiesChanged, this, [this] {
        m_area->forEachCanvas([this](view::CurveView& canvas) { canvas.setUnits(m_document.project().units); });
        m_area->forEachScene([this](view::CurveScene& scene) { scene.setUnitName(model::unitsName(m_document.project().units)); });
        updateStatus();
    });
    auto statusLater = [this](model::CurveId id) {
        if (id == m_selection->currentCurve())
            updateStatus();
    };
    connect(&m_document, &model::Document::geometryChanged, this, statusLater);
    connect(&m_document, &model::Document::curveChanged, this, statusLater);
    connect(m_selection.get(), &model::Selection::currentCurveChanged, this, [this] {
        updateStatus();
        updateActions();
    });
    connect(m_selection.get(), &model::Selection::pointsSelectionChanged, this, &MainWindow::updateActions);
    connect(&m_document, &model::Document::curveChanged, this, &MainWindow::updateActions);
    connect(&m_document, &model::Document::curveInserted, this, &MainWindow::updateActions);
    connect(&m_document, &model::Document::curveRemoved, this, &MainWindow::updateActions);
    newDocument();
}

MainWindow::~MainWindow()
{
    // the docks, the canvas and the scene read the document and the selection, which are members
    // and so die before QWidget's destructor would delete these children: delete them first
    qDeleteAll(findChildren<QWidget*>(Qt::FindDirectChildrenOnly));
    delete m_scene;
}

engine::StandardView MainWindow::shownView() const
{
    return m_area->activeStandardView();
}

void MainWindow::buildDocks()
{
    auto dock = [this](const QString& title, const QString& name, QWidget* content, Qt::DockWidgetArea area) {
        auto* d = new QDockWidget(title, this);
        d->setObjectName(name);
        d->setWidget(content);
        addDockWidget(area, d);
        m_ui->menuPanels->addAction(d->toggleViewAction());
        return d;
    };
    m_curves = new CurvesPanel(m_document, m_editor, *m_selection, this);
    m_properties = new PropertiesPanel(m_document, m_editor, *m_selection, this);
    m_points = new PointsPanel(m_document, m_editor, *m_selection, this);
    m_history = new QUndoView(&m_document.undoStack(), this);
    m_history->setEmptyLabel(tr("<opened document>"));
    m_equations = new EquationsPanel(m_document, *m_selection, this);
    QDockWidget* curves = dock(tr("Curves"), QStringLiteral("curvesDock"), m_curves, Qt::LeftDockWidgetArea);
    QDockWidget* properties = dock(tr("Properties"), QStringLiteral("propertiesDock"), m_properties, Qt::LeftDockWidgetArea);
    QDockWidget* points = dock(tr("Points"), QStringLiteral("pointsDock"), m_points, Qt::RightDockWidgetArea);
    QDockWidget* history = dock(tr("History"), QStringLiteral("historyDock"), m_history, Qt::RightDockWidgetArea);
    QDockWidget* equations = dock(tr("Equations"), QStringLiteral("equationsDock"), m_equations, Qt::BottomDockWidgetArea);
    m_curvature = new CurvaturePanel(m_document, *m_selection, this);
    m_curvatureDock = dock(tr("Curvature"), QStringLiteral("curvatureDock"), m_curvature, Qt::BottomDockWidgetArea);
    tabifyDockWidget(equations, m_curvatureDock);
    equations->raise();
    connectCurvaturePanel();
    // the Points dock widens to show its columns whole (3-D points, Hermite tangents), never
    // narrows on its own, and so never changes for a document that fits
    connect(m_points, &PointsPanel::neededWidthChanged, this, [this, points](int width) {
        if (points->isVisible() && !points->isFloating() && points->width() < width)
            resizeDocks({points}, {width}, Qt::Horizontal);
    });
    splitDockWidget(curves, properties, Qt::Vertical);
    tabifyDockWidget(points, history);
    points->raise();
    // the first layout, once the window has its size (a saved layout replaces it)
    QTimer::singleShot(0, this, [this, curves, properties, points, equations] {
        if (m_layoutRestored)
            return;
        resizeDocks({curves, points}, {300, m_points->typicalWidth(4)}, Qt::Horizontal);  // room for Hermite tangents
        resizeDocks({curves, properties}, {130, 420}, Qt::Vertical);
        resizeDocks({equations}, {190}, Qt::Vertical);
    });
    m_ui->menuPanels->addAction(m_ui->mainToolBar->toggleViewAction());
}

void MainWindow::buildStatusBar()
{
    m_position = new QLabel(this);
    m_zoom = new QLabel(this);
    m_diagnostics = new QLabel(this);
    m_diagnostics->setObjectName(QStringLiteral("statusDiagnostics"));
    statusBar()->addWidget(m_diagnostics, 1);
    statusBar()->addPermanentWidget(m_position);
    statusBar()->addPermanentWidget(m_zoom);
}

void MainWindow::updateTitle()
{
    const QString name = m_path.isEmpty() ? (m_untitledName.isEmpty() ? tr("Untitled") : m_untitledName)
                                          : QFileInfo(m_path).fileName();
    setWindowTitle(tr("%1[*] — Curve Designer").arg(name));
    setWindowModified(!m_document.undoStack().isClean());
}

void MainWindow::updateStatus()
{
    const model::CurveData* c = m_document.curve(m_selection->currentCurve());
    const model::CurveStatus status = c ? model::curveStatus(m_document, c->id) : model::CurveStatus{};
    const bool invalid = status.kind == model::CurveStatus::Kind::Invalid;
    m_diagnostics->setText(invalid ? tr("%1 cannot be drawn: %2").arg(c->name, status.text) : status.text);
    m_diagnostics->setProperty("invalid", invalid);
    m_diagnostics->setStyleSheet(invalid ? QStringLiteral("color: #c62828;") : QString());
}

void MainWindow::readSettings()
{
    QSettings settings;
    if (!restoreGeometry(settings.value(QStringLiteral("window/geometry")).toByteArray()))
        resize(1400, 900);
    m_layoutRestored = restoreState(settings.value(QStringLiteral("window/state")).toByteArray());
    m_ui->actionGrid->setChecked(settings.value(QStringLiteral("view/grid"), true).toBool());
    m_ui->actionSnapToGrid->setChecked(settings.value(QStringLiteral("view/snap"), false).toBool());
    m_ui->actionSnapToObjects->setChecked(settings.value(QStringLiteral("view/snapObjects"), true).toBool());
    m_ui->actionControlPolygon->setChecked(settings.value(QStringLiteral("view/polygon"), false).toBool());
    m_ui->actionCurvatureComb->setChecked(settings.value(QStringLiteral("view/comb"), false).toBool());
    m_ui->actionContinuity->setChecked(settings.value(QStringLiteral("view/continuity"), false).toBool());
    m_ui->actionCompareKinds->setChecked(settings.value(QStringLiteral("view/compareKinds"), false).toBool());
    applyViewSettings(*m_scene, *m_view);
    m_area->restoreState(settings.value(QStringLiteral("window/views")).toByteArray());  // after the toggles: new panes copy them
}

void MainWindow::writeSettings() const
{
    QSettings settings;
    settings.setValue(QStringLiteral("window/geometry"), saveGeometry());
    settings.setValue(QStringLiteral("window/state"), saveState());
    settings.setValue(QStringLiteral("window/views"), m_area->saveState());
    settings.setValue(QStringLiteral("view/grid"), m_ui->actionGrid->isChecked());
    settings.setValue(QStringLiteral("view/snap"), m_ui->actionSnapToGrid->isChecked());
    settings.setValue(QStringLiteral("view/snapObjects"), m_ui->actionSnapToObjects->isChecked());
    settings.setValue(QStringLiteral("view/polygon"), m_ui->actionControlPolygon->isChecked());
    settings.setValue(QStringLiteral("view/comb"), m_ui->actionCurvatureComb->isChecked());
    settings.setValue(QStringLiteral("view/continuity"), m_ui->actionContinuity->isChecked());
    settings.setValue(QStringLiteral("view/compareKinds"), m_ui->actionCompareKinds->isChecked());
}

void MainWindow::closeEvent(QCloseEvent* event)
{
    if (!maybeSave()) {
        event->ignore();
        return;
    }
    writeSettings();
    m_autosaver->discard();  // saved, or the user said to discard the changes
    event->accept();
}

void MainWindow::dragEnterEvent(QDragEnterEvent* event)
{
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile() && url.toLocalFile().endsWith(QLatin1String(".curves"), Qt::CaseInsensitive)) {
            event->acceptProposedAction();
            return;
        }
}

void MainWindow::dropEvent(QDropEvent* event)
{
    for (const QUrl& url : event->mimeData()->urls())
        if (url.isLocalFile() && url.toLocalFile().endsWith(QLatin1String(".curves"), Qt::CaseInsensitive)) {
            event->acceptProposedAction();
            if (maybeSave())
                openFile(url.toLocalFile());
            return;
        }
}

}  // namespace curves::app
