#pragma once
// The designer window: the canvas in the middle, the Curves, Properties, Points, History and
// Equations docks around it, driven entirely by the Document and its undo stack. This class wires
// them together and owns the file workflow (main_window_files.cpp) and the menus
// (main_window_menus.cpp); the canvas and the panels do their own work.

#include "model/document.h"
#include "model/editor.h"
#include "model/selection.h"

#include <QMainWindow>

#include <functional>
#include <memory>
#include <variant>

class QDockWidget;
class QLabel;
class QUndoView;

namespace Ui {
class MainWindow;
}

namespace curves::view {
class CurveScene;
class CurveView;
class SpaceView;
class ViewArea;
}  // namespace curves::view

namespace curves::io {
struct Error;
struct ImportedDrawing;
struct RecoveryEntry;
}  // namespace curves::io

namespace curves::engine {
enum class StandardView;
}

namespace curves::app {

class Autosaver;
class CurvaturePanel;
class CurvesPanel;
class EquationsPanel;
class PointsPanel;
class PropertiesPanel;

class MainWindow final : public QMainWindow {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(MainWindow)

public:
    explicit MainWindow(QWidget* parent = nullptr);
    ~MainWindow() override;

    // Opens a project; on failure shows why and keeps the current document. False if refused.
    bool openFile(const QString& path);
    bool openExample(const QString& resourcePath);
    // A file of the bundled examples (installed, or in the source tree): opened as an untitled copy.
    [[nodiscard]] static bool isBundledExample(const QString& path);
    bool saveTo(const QString& path);
    [[nodiscard]] QString filePath() const noexcept { return m_path; }

    // For tests and the panels: the parts of the window.
    [[nodiscard]] model::Document& document() noexcept { return m_document; }
    [[nodiscard]] model::Editor& editor() noexcept { return m_editor; }
    [[nodiscard]] model::Selection& selection() noexcept { return *m_selection; }
    [[nodiscard]] view::CurveView* canvas() const noexcept { return m_view; }
    [[nodiscard]] view::CurveScene* scene() const noexcept { return m_scene; }
    [[nodiscard]] view::ViewArea* viewArea() const noexcept { return m_area; }
    [[nodiscard]] PropertiesPanel* propertiesPanel() const noexcept { return m_properties; }
    [[nodiscard]] PointsPanel* pointsPanel() const noexcept { return m_points; }
    [[nodiscard]] EquationsPanel* equationsPanel() const noexcept { return m_equations; }
    [[nodiscard]] CurvaturePanel* curvaturePanel() const noexcept { return m_curvature; }
    [[nodiscard]] QDockWidget* curvatureDock() const noexcept { return m_curvatureDock; }
    [[nodiscard]] Ui::MainWindow& ui() noexcept { return *m_ui; }
    // The view the canvas shows, as export and print name it (their default view).
    [[nodiscard]] engine::StandardView shownView() const;

    // Save / Discard / Cancel when there are unsaved changes; true if it is fine to go on.
    bool maybeSave();

    // main_window_recovery.cpp: after a crash, the autosaved drawings waiting in the recovery
    // store are offered (Recover / Discard / Later); recovered ones open here if this window is
    // empty, else each in a new window. Nothing happens when none are waiting.
    void offerRecovery(bool sayIfNone = false);
    // Opens a recovered drawing: modified, with its original path; false (and a message) if it
    // cannot be read or another window took it.
    bool recover(const io::RecoveryEntry& entry);
    // File > Revert to Saved: the file as last saved, after a confirmation if there are changes.
    void revertToSaved();
    [[nodiscard]] Autosaver& autosaver() noexcept { return *m_autosaver; }

protected:
    void closeEvent(QCloseEvent* event) override;
    void dragEnterEvent(QDragEnterEvent* event) override;
    void dropEvent(QDropEvent* event) override;

private:
    // main_window.cpp
    void buildDocks();
    void buildStatusBar();
    void updateTitle();
    void updateStatus();
    void readSettings();
    void writeSettings() const;
    // main_window_views.cpp: the views in the middle and the View menu's commands
    void buildViews();
    void connectViewActions();
    void connectCanvas(view::CurveScene* scene, view::CurveView* canvas);
    void connectSpaceView(view::SpaceView* space);
    void applyViewSettings(view::CurveScene& scene, view::CurveView& canvas) const;  // the View menu's toggles
    void connectCurvaturePanel();  // its cursor linked both ways with every view
    void fitViewsUntilUserNavigates();
    void updateZoomLabel();
    // main_window_menus.cpp
    void connectActions();
    void connectCombScale();
    void buildCurveMenus();
    void updateActions();
    void showContextMenu(const QPoint& screenPos, model::CurveId curve, int point, int segment, double t);
    void copyCurrentCurve();
    void pasteCurves();
    void deleteSelection();
    // main_window_shapes.cpp
    struct TransformTarget : model::Selection::ShapeTarget {
        bool spatial = false;  // a 3-D curve among them
        engine::Vec3 centre = engine::Vec3::Zero();
    };
    [[nodiscard]] TransformTarget transformTarget() const;
    void connectShapeActions();
    void transformDialog(int mode);
    void applyTransform(const engine::AffineMap& map, const QString& description);
    void flip(bool horizontally);
    void duplicateSelection();
    void splitAtSelectedPoint();
    void joinSelectedCurves();
    void setSelectedNodeType(engine::NodeType type);
    void updateNodeTypeActions(const model::CurveData* current);
    void reportSplit(const QString& name, const std::optional<model::Editor::SplitOutcome>& outcome);
    // main_window_files.cpp
    void newDocument();
    void openDialog();
    bool save();
    bool saveAsDialog();
    void exportDialog();
    void importPointsDialog();
    void importSvgDialog();
    void importDxfDialog();
    void fitDialog();
    // An SVG or DXF import: the file dialog, the report when it says more than approximations, the curves.
    void importDrawingDialog(const QString& title, const QString& filter,
                             const std::function<std::variant<io::ImportedDrawing, io::Error>(const QString&, model::Units)>& read);
    // Adds imported curves as one undo step and shows them: selected, the views zoomed to fit.
    void addImportedCurves(std::vector<model::CurveData> curves, const QString& fileName);
    void printPreview();
    [[nodiscard]] QString displayName() const;  // the file's name, or the example's, or empty
    void print();
    void addRecentFile(const QString& path);
    void rebuildRecentMenu();
    void buildExamplesMenu();
    void adopt(model::Project project, const QString& path, const QStringList& warnings);
    void showExampleViews();  // Four Views for an example with space curves
    void updateFileActions();  // Revert to Saved needs a file and changes
    [[nodiscard]] bool isEmptyUntitled() const;  // a fresh window: nothing drawn, nothing saved

    std::unique_ptr<Ui::MainWindow> m_ui;
    model::Document m_document;
    model::Editor m_editor{m_document};
    std::unique_ptr<model::Selection> m_selection;
    view::CurveScene* m_scene = nullptr;
    view::CurveView* m_view = nullptr;  // the main canvas (the Top pane of Four Views)
    view::ViewArea* m_area = nullptr;
    CurvesPanel* m_curves = nullptr;
    PropertiesPanel* m_properties = nullptr;
    PointsPanel* m_points = nullptr;
    EquationsPanel* m_equations = nullptr;
    CurvaturePanel* m_curvature = nullptr;
    QDockWidget* m_curvatureDock = nullptr;
    QUndoView* m_history = nullptr;
    Autosaver* m_autosaver = nullptr;
    QLabel* m_position = nullptr;
    QLabel* m_zoom = nullptr;
    QLabel* m_diagnostics = nullptr;
    QString m_path;          // empty: not saved yet
    QString m_untitledName;  // shown when there is no path (an example's title)
    bool m_layoutRestored = false;
    QByteArray m_lastPasted;  // what the last paste read, and how often in a row
    int m_pasteCount = 0;
};

}  // namespace curves::app
