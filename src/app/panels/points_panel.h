#pragma once
// The Points dock: the current curve's coordinates (and Hermite tangents) as an editable table.
// Selecting rows selects the points on the canvas, and the other way round.

#include "model/point_table_model.h"
#include "model/selection.h"

#include <QWidget>

class QTableView;

namespace curves::app {

class PointsPanel final : public QWidget {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PointsPanel)

public:
    PointsPanel(const model::Document& document, model::Editor& editor, model::Selection& selection, QWidget* parent = nullptr);
    [[nodiscard]] QTableView* table() const noexcept { return m_table; }
    [[nodiscard]] model::PointTableModel* model() const noexcept { return m_model; }

private:
    void selectionFromTable();
    void selectionToTable();

    model::Selection& m_selection;
    model::PointTableModel* m_model;
    QTableView* m_table;
    bool m_syncing = false;
};

}  // namespace curves::app
