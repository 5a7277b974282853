#pragma once
// The middle of the window: one view (Top, Front or Right, on the main canvas, or the 3-D view)
// or Four Views, as CAD programs lay them out: Top and 3-D above, Front and Right below, in
// splitters whose vertical divisions move together. Every view observes the same document and
// selection, so a drag in one moves the point in all. The 3-D view is made the first time it is
// shown; the Front and Right panes live only while Four Views is shown (hidden, they would still
// follow every edit). The pane clicked last is the active one (zoom commands, export's default view).
// The arrangement, the divisions and the 3-D camera's angles are saved with the window layout.

#include "model/document.h"
#include "model/editor.h"
#include "model/selection.h"
#include "view/scene_coordinates.h"

#include <QWidget>

#include <functional>
#include <optional>
#include <utility>
#include <vector>

class QSplitter;

namespace curves::engine {
enum class StandardView;
}

namespace curves::view {

class CurveScene;
class CurveView;
class SpaceView;

class ViewArea final : public QWidget {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(ViewArea)

public:
    enum class Shown { Top, Front, Right, Space, Four };

    // `canvas` (over `scene`) is the main canvas: the single 2-D view, and the Top pane of Four Views.
    ViewArea(const model::Document& document, model::Editor& editor, model::Selection& selection, CurveScene* scene,
             CurveView* canvas, QWidget* parent = nullptr);
    ~ViewArea() override;

    void show(Shown shown);
    [[nodiscard]] Shown shown() const noexcept { return m_shown; }

    // The pane clicked or focused last among those shown: a 2-D canvas, or the 3-D view (then
    // activeCanvas() is null).
    [[nodiscard]] CurveView* activeCanvas() const;
    [[nodiscard]] SpaceView* activeSpaceView() const;
    [[nodiscard]] SpaceView* spaceView() const noexcept { return m_space; }  // null until first shown
    // The view the active pane shows, as export and print name it (the 3-D view: Iso).
    [[nodiscard]] engine::StandardView activeStandardView() const;
    // Every 2-D pane made so far, the main canvas first.
    [[nodiscard]] std::vector<CurveView*> canvases() const;
    void forEachScene(const std::function<void(CurveScene&)>& apply) const;
    void forEachCanvas(const std::function<void(CurveView&)>& apply) const;

    [[nodiscard]] QByteArray saveState() const;
    bool restoreState(const QByteArray& state);  // false (nothing changed) if it is not one of ours

signals:
    // A 2-D pane was made (the window connects its status, messages and context menu).
    void canvasCreated(curves::view::CurveScene* scene, curves::view::CurveView* canvas);
    void spaceViewCreated(curves::view::SpaceView* view);
    void shownChanged(curves::view::ViewArea::Shown shown);
    void activeChanged();

protected:
    bool eventFilter(QObject* watched, QEvent* event) override;
    void resizeEvent(QResizeEvent* event) override;

private:
    [[nodiscard]] CurveView* sidePane(Plane plane);  // Front or Right pane of Four Views, made on demand
    [[nodiscard]] SpaceView* space();                // the 3-D view, made on demand
    void setActive(QWidget* pane);
    void arrangeFour();
    void arrangeSingle(QWidget* pane);
    void watch(QWidget* pane);
    void applyFractions();  // the restored divisions, as fractions of the area
    void dropSidePanes();   // leaving Four Views: the Front and Right panes go, their divisions are kept


    const model::Document& m_document;
    model::Editor& m_editor;
    model::Selection& m_selection;
    CurveScene* m_mainScene;
    CurveView* m_main;
    CurveScene* m_frontScene = nullptr;
    CurveScene* m_rightScene = nullptr;
    CurveView* m_front = nullptr;
    CurveView* m_right = nullptr;
    SpaceView* m_space = nullptr;
    QSplitter* m_rows = nullptr;  // Four Views: two rows...
    QSplitter* m_upper = nullptr;  // ...of two panes each
    QSplitter* m_lower = nullptr;
    QWidget* m_active = nullptr;
    // Restored divisions (the upper pane's share of the height, the left panes' of the width),
    // applied as the window settles into its size, until the user moves a divider.
    std::optional<std::pair<double, double>> m_fractions;
    Shown m_shown = Shown::Top;
};

}  // namespace curves::view
