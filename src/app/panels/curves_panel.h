#pragma once
// The Curves dock: every curve of the document with its colour, name (editable), kind, and
// visibility and lock toggles; buttons to add a curve of any kind, remove, and reorder. A pure
// view over model::CurveListModel; the current curve follows the selection both ways.

#include "model/curve_list_model.h"
#include "model/selection.h"

#include <QWidget>

class QListView;
class QToolButton;

namespace curves::app {

class CurvesPanel final : public QWidget {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(CurvesPanel)

public:
    CurvesPanel(model::Document& document, model::Editor& editor, model::Selection& selection, QWidget* parent = nullptr);
    [[nodiscard]] QListView* list() const noexcept { return m_list; }

private:
    void syncCurrentRow();
    void updateButtons();

    model::Document& m_document;
    model::Editor& m_editor;
    model::Selection& m_selection;
    model::CurveListModel* m_model;
    QListView* m_list;
    QToolButton *m_add, *m_remove, *m_up, *m_down;
    bool m_syncing = false;  // the list follows the selection: its signals are not the user's
};

}  // namespace curves::app
