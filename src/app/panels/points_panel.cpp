#include "app/panels/points_panel.h"

#include <QHeaderView>
#include <QScrollBar>
#include <QStyle>
#include <QItemSelectionModel>
#include <QTableView>
#include <QVBoxLayout>

namespace curves::app {

PointsPanel::PointsPanel(const model::Document& document, model::Editor& editor, model::Selection& selection, QWidget* parent)
    : QWidget(parent), m_selection(selection), m_model(new model::PointTableModel(document, editor, this)),
      m_table(new QTableView(this))
{
    m_table->setObjectName(QStringLiteral("pointTable"));
    m_table->setModel(m_model);
    m_table->setSelectionBehavior(QAbstractItemView::SelectRows);
    m_table->setSelectionMode(QAbstractItemView::ExtendedSelection);
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Interactive);
    m_table->horizontalHeader()->setStretchLastSection(true);
    m_table->verticalHeader()->setDefaultSectionSize(m_table->fontMetrics().height() + 6);
    m_table->verticalHeader()->setSectionResizeMode(QHeaderView::Fixed);  // uniform rows: 100,000 points stay fast
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_table);
    connect(&selection, &model::Selection::currentCurveChanged, this, [this](model::CurveId id) {
        m_model->setCurve(id);
        selectionToTable();
    });
    connect(&selection, &model::Selection::pointsSelectionChanged, this, &PointsPanel::selectionToTable);
    connect(m_table->selectionModel(), &QItemSelectionModel::selectionChanged, this, &PointsPanel::selectionFromTable);
    connect(m_model, &QAbstractItemModel::modelReset, this, &PointsPanel::selectionToTable);
    connect(m_model, &QAbstractItemModel::modelReset, this, [this] { fitColumns(); });
    connect(m_model, &QAbstractItemModel::rowsInserted, this, [this](const QModelIndex&, int first, int last) { fitColumns(first, last); });
    connect(m_model, &QAbstractItemModel::dataChanged, this, [this](const QModelIndex& first, const QModelIndex& last) {
        fitColumns(first.row(), last.row());
    });
    m_model->setCurve(selection.currentCurve());
    fitColumns();
}

int PointsPanel::cellWidth(int row, int column) const
{
    const QString text = m_model->data(m_model->index(row, column), Qt::DisplayRole).toString();
    return m_table->fontMetrics().horizontalAdvance(text);
}

void PointsPanel::fitColumns(int firstRow, int lastRow)
{
    // Each column as wide as its widest number, measured on at most maxMeasuredRows rows spread
    // over the table (a million rows are not all measured; every number has at most 14
    // characters, so a sample finds the width), never narrower than before for an edit.
    const int rows = m_model->rowCount(), columns = m_model->columnCount();
    const bool whole = firstRow < 0;
    if (whole) {
        firstRow = 0;
        lastRow = rows - 1;
        m_widths.assign(std::size_t(columns), m_table->fontMetrics().horizontalAdvance(QStringLiteral("-000.000")));
    }
    m_widths.resize(std::size_t(columns), 0);
    const int span = lastRow - firstRow + 1;
    const int step = std::max(1, span / maxMeasuredRows);
    for (int c = 0; c < columns; ++c) {
        int& width = m_widths[std::size_t(c)];
        for (int r = firstRow; r <= lastRow && r < rows; r += step)
            width = std::max(width, cellWidth(r, c));
        if (span > 0 && lastRow < rows)
            width = std::max(width, cellWidth(lastRow, c));
    }
    const int padding = cellPadding();
    int total = 0;
    for (int c = 0; c < columns; ++c) {
        const int width = m_widths[std::size_t(c)] + padding;
        if (whole || m_table->horizontalHeader()->sectionSize(c) < width)
            m_table->horizontalHeader()->resizeSection(c, width);
        total += width;  // not the section's size: the last one stretches over what is left
    }
    // what the dock needs to show every column whole
    const int needed = total + chromeWidth();
    if (needed != m_neededWidth) {
        m_neededWidth = needed;
        updateGeometry();
        emit neededWidthChanged(needed);
    }
}

int PointsPanel::cellPadding() const
{
    return 2 * m_table->style()->pixelMetric(QStyle::PM_FocusFrameHMargin, nullptr, m_table) + 12;
}

int PointsPanel::chromeWidth() const
{
    const QMargins margins = layout()->contentsMargins();
    const int header = std::max(m_table->verticalHeader()->sizeHint().width(), m_table->fontMetrics().horizontalAdvance(QStringLiteral("00000")));
    return header + m_table->verticalScrollBar()->sizeHint().width() + 2 * m_table->frameWidth() + margins.left() + margins.right();
}

int PointsPanel::typicalWidth(int columns) const
{
    return columns * (m_table->fontMetrics().horizontalAdvance(QStringLiteral("-0.00000000")) + cellPadding()) + chromeWidth();
}

QSize PointsPanel::sizeHint() const
{
    return {std::max(m_neededWidth, 200), QWidget::sizeHint().height()};
}

void PointsPanel::selectionFromTable()
{
    if (m_syncing)
        return;
    std::vector<int> rows;
    for (const QModelIndex& index : m_table->selectionModel()->selectedRows())
        rows.push_back(index.row());
    m_syncing = true;
    m_selection.selectPoints(std::move(rows));
    m_syncing = false;
}

void PointsPanel::selectionToTable()
{
    if (m_syncing)
        return;
    m_syncing = true;
    QItemSelection rows;
    const std::vector<int>& points = m_selection.points();
    const int lastColumn = std::max(m_model->columnCount() - 1, 0);
    for (std::size_t k = 0; k < points.size();) {  // contiguous runs become one range each
        std::size_t end = k + 1;
        while (end < points.size() && points[end] == points[end - 1] + 1)
            ++end;
        rows.select(m_model->index(points[k], 0), m_model->index(points[end - 1], lastColumn));
        k = end;
    }
    m_table->selectionModel()->select(rows, QItemSelectionModel::ClearAndSelect);
    if (!points.empty())
        m_table->scrollTo(m_model->index(points.back(), 0));
    m_syncing = false;
}

}  // namespace curves::app
