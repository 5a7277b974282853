#include "app/panels/points_panel.h"

#include <QHeaderView>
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
    m_table->horizontalHeader()->setSectionResizeMode(QHeaderView::Stretch);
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
    m_model->setCurve(selection.currentCurve());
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
