// MainWindow: the views in the middle (one, or Four Views) and the View menu's commands, which
// act on every view (toggles) or on the active one (zoom).

#include "app/main_window.h"

#include "app/preferences_dialog.h"

#include "app/panels/curvature_panel.h"

#include "ui_main_window.h"
#include "view/curve_scene.h"
#include "view/curve_view.h"
#include "view/space_view.h"
#include "view/view_area.h"

#include <QActionGroup>
#include <QDockWidget>
#include <QLabel>
#include <QStatusBar>

namespace curves::app {

using view::ViewArea;

void MainWindow::buildViews()
{
    m_scene = new view::CurveScene(m_document, m_editor, *m_selection, this);
    m_view = new view::CurveView(m_scene, this);
    m_view->setObjectName(QStringLiteral("canvas"));
    m_area = new ViewArea(m_document, m_editor, *m_selection, m_scene, m_view, this);
    setCentralWidget(m_area);
    connect(m_area, &ViewArea::canvasCreated, this, &MainWindow::connectCanvas);
    connect(m_area, &ViewArea::spaceViewCreated, this, &MainWindow::connectSpaceView);
    connect(m_area, &ViewArea::activeChanged, this, &MainWindow::updateZoomLabel);
    connect(m_area, &ViewArea::shownChanged, this, [this](ViewArea::Shown shown) {
        const std::pair<ViewArea::Shown, QAction*> actions[] = {
            {ViewArea::Shown::Top, m_ui->actionViewTop},     {ViewArea::Shown::Front, m_ui->actionViewFront},
            {ViewArea::Shown::Right, m_ui->actionViewRight}, {ViewArea::Shown::Space, m_ui->actionView3D},
            {ViewArea::Shown::Four, m_ui->actionFourViews}};
        for (const auto& [s, a] : actions)
            a->setChecked(s == shown);
    });
    connectCanvas(m_scene, m_view);
}

void MainWindow::applyViewSettings(view::CurveScene& scene, view::CurveView& canvas) const
{
    const Ui::MainWindow& ui = *m_ui;
    canvas.setUnits(m_document.project().units);
    canvas.setShowGrid(ui.actionGrid->isChecked());
    canvas.setFixedGridStep(gridStepSetting());
    scene.setSnapToGrid(ui.actionSnapToGrid->isChecked());
    scene.setSnapToObjects(ui.actionSnapToObjects->isChecked());
    scene.setShowControlPolygon(ui.actionControlPolygon->isChecked());
    scene.setShowComb(ui.actionCurvatureComb->isChecked());
    scene.setShowContinuity(ui.actionContinuity->isChecked());
    scene.setCompareKinds(ui.actionCompareKinds->isChecked());
    scene.setTool(ui.actionAddTool->isChecked()       ? view::CurveScene::Tool::Add
                  : ui.actionMeasureTool->isChecked() ? view::CurveScene::Tool::Measure
                  : ui.actionTransformTool->isChecked() ? view::CurveScene::Tool::Transform
                                                      : view::CurveScene::Tool::Select);
    scene.setUnitName(model::unitsName(m_document.project().units));
    scene.setTrackCurrentCurve(m_ui->actionCurvatureGraph->isChecked());
    if (&scene != m_scene)
        scene.setNewCurveKind(m_scene->newCurveKind());
}

void MainWindow::connectCurvaturePanel()
{
    connect(m_curvature, &CurvaturePanel::placeHovered, this, [this](model::CurveId id, int segment, double t) {
        const engine::PiecewiseCurve* curve = m_document.solved(id);
        const std::optional<engine::Vec3> at = curve ? std::optional(curve->point(segment, t)) : std::nullopt;
        m_area->forEachScene([&at](view::CurveScene& s) { s.setCursorMarker(at); });
    });
    connect(m_curvature, &CurvaturePanel::hoverLeft, this,
            [this] { m_area->forEachScene([](view::CurveScene& s) { s.setCursorMarker(std::nullopt); }); });
    // View > Curvature Graph shows the panel and brings its tab to the front (the dock's own
    // toggle would close a panel that sits behind another tab)
    connect(m_ui->actionCurvatureGraph, &QAction::triggered, this, [this](bool on) {
        if (on) {
            m_curvatureDock->show();
            m_curvatureDock->raise();
        } else {
            m_curvatureDock->hide();
        }
    });
    connect(m_curvatureDock, &QDockWidget::visibilityChanged, this, [this](bool visible) {
        m_ui->actionCurvatureGraph->setChecked(visible);
        m_curvature->setActive(visible);
        m_area->forEachScene([visible](view::CurveScene& s) { s.setTrackCurrentCurve(visible); });
    });
}

void MainWindow::connectCanvas(view::CurveScene* scene, view::CurveView* canvas)
{
    connect(scene, &view::CurveScene::currentCurveHovered, this, [this](int segment, double t) {
        m_curvature->showPlace(segment >= 0 ? std::optional(engine::ProfilePlace{segment, t}) : std::nullopt);
    });
    if (scene != m_scene)  // the main canvas takes the settings when they are read
        applyViewSettings(*scene, *canvas);
    connect(scene, &view::CurveScene::cursorMoved, this, [this, scene](const QPointF& p) {
        const view::Projection& seen = scene->projection();  // the axes this view shows
        m_position->setText(tr("%1 %2  %3 %4 %5")
                                .arg(view::Projection::axisName(seen.horizontal()))
                                .arg(p.x(), 0, 'f', 3)
                                .arg(view::Projection::axisName(seen.vertical()))
                                .arg(p.y(), 0, 'f', 3)
                                .arg(model::unitsName(m_document.project().units)));
    });
    connect(canvas, &view::CurveView::zoomChanged, this, [this, canvas] {
        if (m_area && m_area->activeCanvas() == canvas)
            updateZoomLabel();
    });
    connect(scene, &view::CurveScene::contextMenuWanted, this, &MainWindow::showContextMenu);
    connect(scene, &view::CurveScene::transformRequested, this, &MainWindow::applyTransform);
    connect(scene, &view::CurveScene::message, this, [this](const QString& text) { statusBar()->showMessage(text, 5000); });
}

void MainWindow::connectSpaceView(view::SpaceView* space)
{
    space->setShowGrid(m_ui->actionGrid->isChecked());
    space->setAddTool(m_ui->actionAddTool->isChecked());
    connect(space, &view::SpaceView::message, this, [this](const QString& text) { statusBar()->showMessage(text, 5000); });
    connect(space, &view::SpaceView::contextMenuWanted, this, &MainWindow::showContextMenu);
    connect(space, &view::SpaceView::cameraChanged, this, [this, space] {
        if (m_area->activeSpaceView() == space)
            updateZoomLabel();
    });
}

void MainWindow::updateZoomLabel()
{
    if (const view::CurveView* canvas = m_area->activeCanvas())
        m_zoom->setText(tr("Zoom %1%").arg(canvas->zoomPercent(), 0, 'g', 4));
    else if (const view::SpaceView* space = m_area->activeSpaceView())
        m_zoom->setText(tr("3-D zoom %1%").arg(100.0 * space->camera().zoom / m_view->actualSizeZoom(), 0, 'g', 4));
}

void MainWindow::fitViewsUntilUserNavigates()
{
    m_area->forEachCanvas([](view::CurveView& canvas) { canvas.fitUntilUserNavigates(); });
    if (view::SpaceView* space = m_area->spaceView())
        space->fitUntilUserNavigates();
}

void MainWindow::connectViewActions()
{
    Ui::MainWindow& ui = *m_ui;
    // zoom: the active view
    auto zoom = [this](void (view::CurveView::*onCanvas)(), void (view::SpaceView::*onSpace)()) {
        return [this, onCanvas, onSpace] {
            if (view::CurveView* canvas = m_area->activeCanvas())
                (canvas->*onCanvas)();
            else if (view::SpaceView* space = m_area->activeSpaceView())
                (space->*onSpace)();
        };
    };
    connect(ui.actionZoomIn, &QAction::triggered, this, zoom(&view::CurveView::zoomIn, &view::SpaceView::zoomIn));
    connect(ui.actionZoomOut, &QAction::triggered, this, zoom(&view::CurveView::zoomOut, &view::SpaceView::zoomOut));
    connect(ui.actionZoomToFit, &QAction::triggered, this, zoom(&view::CurveView::zoomToFit, &view::SpaceView::zoomToFit));
    connect(ui.actionActualSize, &QAction::triggered, this, [this] {
        if (view::CurveView* canvas = m_area->activeCanvas())
            canvas->actualSize();
        else if (view::SpaceView* space = m_area->activeSpaceView()) {
            view::SpaceCamera c = space->camera();  // true size in the plane through the target
            c.zoom = m_view->actualSizeZoom();
            space->setCamera(c);
        }
    });
    // toggles: every view
    connect(ui.actionGrid, &QAction::toggled, this, [this](bool on) {
        m_area->forEachCanvas([on](view::CurveView& canvas) { canvas.setShowGrid(on); });
        if (view::SpaceView* space = m_area->spaceView())
            space->setShowGrid(on);
    });
    auto everyScene = [this](void (view::CurveScene::*set)(bool)) {
        return [this, set](bool on) { m_area->forEachScene([set, on](view::CurveScene& s) { (s.*set)(on); }); };
    };
    connect(ui.actionSnapToGrid, &QAction::toggled, this, everyScene(&view::CurveScene::setSnapToGrid));
    connect(ui.actionSnapToObjects, &QAction::toggled, this, everyScene(&view::CurveScene::setSnapToObjects));
    connect(ui.actionControlPolygon, &QAction::toggled, this, everyScene(&view::CurveScene::setShowControlPolygon));
    connect(ui.actionCurvatureComb, &QAction::toggled, this, everyScene(&view::CurveScene::setShowComb));
    connect(ui.actionContinuity, &QAction::toggled, this, everyScene(&view::CurveScene::setShowContinuity));
    connect(ui.actionCompareKinds, &QAction::toggled, this, everyScene(&view::CurveScene::setCompareKinds));
    connectCombScale();
    // which views: one of five
    auto* shown = new QActionGroup(this);
    const std::pair<QAction*, ViewArea::Shown> shownActions[] = {
        {ui.actionViewTop, ViewArea::Shown::Top},     {ui.actionViewFront, ViewArea::Shown::Front},
        {ui.actionViewRight, ViewArea::Shown::Right}, {ui.actionView3D, ViewArea::Shown::Space},
        {ui.actionFourViews, ViewArea::Shown::Four}};
    for (const auto& [a, which] : shownActions) {
        shown->addAction(a);
        connect(a, &QAction::triggered, this, [this, which = which] { m_area->show(which); });
    }
    auto* tools = new QActionGroup(this);
    tools->addAction(ui.actionSelectTool);
    tools->addAction(ui.actionAddTool);
    tools->addAction(ui.actionMeasureTool);
    tools->addAction(ui.actionTransformTool);
    ui.actionSelectTool->setChecked(true);
    auto tool = [this](view::CurveScene::Tool t) {
        return [this, t] {
            m_area->forEachScene([t](view::CurveScene& s) { s.setTool(t); });
            if (view::SpaceView* space = m_area->spaceView())
                space->setAddTool(t == view::CurveScene::Tool::Add);
        };
    };
    connect(ui.actionSelectTool, &QAction::triggered, this, tool(view::CurveScene::Tool::Select));
    connect(ui.actionAddTool, &QAction::triggered, this, tool(view::CurveScene::Tool::Add));
    connect(ui.actionMeasureTool, &QAction::triggered, this, tool(view::CurveScene::Tool::Measure));
    connect(ui.actionTransformTool, &QAction::triggered, this, tool(view::CurveScene::Tool::Transform));
}

}  // namespace curves::app
