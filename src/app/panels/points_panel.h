#pragma once
// The Points dock: the current curve's coordinates (and Hermite tangents) as an editable table.
// Selecting rows selects the points on the canvas, and the other way round.

#include "model/point_table_model.h"
#include "model/selection.h"

#include <QWidget>

#include <vector>

class QTableView;

namespace curves::app {

class PointsPanel final : public QWidget {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PointsPanel)

public:
    PointsPanel(const model::Document& document, model::Editor& editor, model::Selection& selection, QWidget* parent = nullptr);
    [[nodiscard]] QTableView* table() const noexcept { return m_table; }
    [[nodiscard]] model::PointTableModel* model() const noexcept { return m_model; }
    // The width that shows every column whole; the window widens the dock to it when needed.
    [[nodiscard]] int neededWidth() const noexcept { return m_neededWidth; }
    [[nodiscard]] QSize sizeHint() const override;
    // The width for `columns` columns of ordinary numbers ("-0.12345678"): the dock's first width.
    [[nodiscard]] int typicalWidth(int columns) const;
    static constexpr int maxMeasuredRows = 2000;

signals:
    void neededWidthChanged(int width);

private:
    void selectionFromTable();
    void selectionToTable();
    void fitColumns(int firstRow = -1, int lastRow = -1);  // rows -1: the whole table anew
    [[nodiscard]] int cellWidth(int row, int column) const;
    [[nodiscard]] int cellPadding() const;
    [[nodiscard]] int chromeWidth() const;  // headers, scroll bar, frame and margins

    model::Selection& m_selection;
    model::PointTableModel* m_model;
    QTableView* m_table;
    bool m_syncing = false;
    std::vector<int> m_widths;  // the widest text of each column
    int m_neededWidth = 0;
};

}  // namespace curves::app
