#include "app/panels/curves_panel.h"

#include "model/editor.h"
#include "model/kind_names.h"

#include <QEvent>
#include <QGuiApplication>
#include <QHBoxLayout>
#include <QListView>
#include <QMenu>
#include <QScopedValueRollback>
#include <QMouseEvent>
#include <QPainter>
#include <QStyledItemDelegate>
#include <QToolButton>
#include <QVBoxLayout>

#include <algorithm>

namespace curves::app {

namespace {

using model::CurveListModel;

// Paints a row as [swatch] name (kind) .... [eye] [lock]; clicks on the eye and the lock toggle them.
class CurveRowDelegate final : public QStyledItemDelegate {
public:
    using QStyledItemDelegate::QStyledItemDelegate;

    static QRect eyeRect(const QRect& row) { return {row.right() - 44, row.center().y() - 8, 18, 16}; }
    static QRect lockRect(const QRect& row) { return {row.right() - 22, row.center().y() - 8, 18, 16}; }

    void paint(QPainter* p, const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        QStyleOptionViewItem opt = option;
        initStyleOption(&opt, index);
        const QString name = opt.text;
        opt.text.clear();
        opt.icon = QIcon();
        opt.features &= ~QStyleOptionViewItem::HasDecoration;
        opt.widget->style()->drawControl(QStyle::CE_ItemViewItem, &opt, p, opt.widget);
        p->save();
        p->setRenderHint(QPainter::Antialiasing);
        const QRect r = option.rect;
        const QColor color = index.data(CurveListModel::ColorRole).value<QColor>();
        p->setPen(QPen(color.darker(140), 1));
        p->setBrush(color);
        p->drawRoundedRect(QRect(r.left() + 6, r.center().y() - 6, 12, 12), 2, 2);
        const bool visible = index.data(CurveListModel::VisibleRole).toBool();
        const bool locked = index.data(CurveListModel::LockedRole).toBool();
        const bool problem = !index.data(CurveListModel::ProblemRole).toString().isEmpty();
        const QColor text = opt.palette.color(opt.state & QStyle::State_Selected ? QPalette::HighlightedText : QPalette::Text);
        p->setPen(visible ? text : QColor(150, 150, 150));
        const QRect textRect(r.left() + 24, r.top(), r.width() - 24 - 50, r.height());
        const QString kind = index.data(CurveListModel::KindRole).toString();
        const QString line = name + QStringLiteral("  ") + (problem ? tr("(cannot be drawn)") : kind);
        p->drawText(textRect, Qt::AlignVCenter | Qt::AlignLeft, p->fontMetrics().elidedText(line, Qt::ElideRight, textRect.width()));
        // the eye: open when visible, struck through when hidden
        const QRect eye = eyeRect(r);
        p->setPen(QPen(visible ? text : QColor(160, 160, 160), 1.3));
        p->setBrush(Qt::NoBrush);
        p->drawEllipse(eye.adjusted(2, 4, -2, -4));
        p->setBrush(visible ? text : QColor(160, 160, 160));
        p->drawEllipse(eye.center(), 2, 2);
        if (!visible)
            p->drawLine(eye.bottomLeft() + QPoint(3, -2), eye.topRight() + QPoint(-3, 2));
        // the padlock: closed and dark when locked
        const QRect lock = lockRect(r);
        p->setPen(QPen(locked ? text : QColor(175, 175, 175), 1.3));
        p->setBrush(locked ? text : Qt::transparent);
        p->drawRect(QRect(lock.left() + 4, lock.top() + 7, 10, 8));
        p->setBrush(Qt::NoBrush);
        p->drawArc(QRect(lock.left() + 6, lock.top() + 1, 6, 10), locked ? 0 : 30 * 16, 180 * 16);
        p->restore();
    }

    QSize sizeHint(const QStyleOptionViewItem& option, const QModelIndex& index) const override
    {
        QSize s = QStyledItemDelegate::sizeHint(option, index);
        s.setHeight(std::max(s.height(), 24));
        return s;
    }

    bool editorEvent(QEvent* event, QAbstractItemModel* model, const QStyleOptionViewItem& option,
                     const QModelIndex& index) override
    {
        if (event->type() == QEvent::MouseButtonRelease) {
            const QPoint pos = static_cast<QMouseEvent*>(event)->position().toPoint();
            if (eyeRect(option.rect).contains(pos))
                return model->setData(index, !index.data(CurveListModel::VisibleRole).toBool(), CurveListModel::VisibleRole);
            if (lockRect(option.rect).contains(pos))
                return model->setData(index, !index.data(CurveListModel::LockedRole).toBool(), CurveListModel::LockedRole);
        }
        return QStyledItemDelegate::editorEvent(event, model, option, index);
    }
};

QToolButton* button(const QString& text, const QString& tip, QWidget* parent)
{
    auto* b = new QToolButton(parent);
    b->setText(text);
    b->setToolTip(tip);
    b->setAutoRaise(true);
    return b;
}

}  // namespace

CurvesPanel::CurvesPanel(model::Document& document, model::Editor& editor, model::Selection& selection, QWidget* parent)
    : QWidget(parent), m_document(document), m_editor(editor), m_selection(selection),
      m_model(new model::CurveListModel(document, editor, this)), m_list(new QListView(this))
{
    m_list->setObjectName(QStringLiteral("curveList"));
    m_list->setModel(m_model);
    m_list->setItemDelegate(new CurveRowDelegate(m_list));
    m_list->setEditTriggers(QAbstractItemView::DoubleClicked | QAbstractItemView::EditKeyPressed);
    m_list->setSelectionMode(QAbstractItemView::ExtendedSelection);  // several curves for Transform, Join, Delete
    m_list->setUniformItemSizes(true);
    m_add = button(tr("+"), tr("Add a curve"), this);
    m_add->setPopupMode(QToolButton::InstantPopup);
    auto* kinds = new QMenu(m_add);
    for (engine::CurveKind kind : engine::allCurveKinds)
        kinds->addAction(model::kindDisplayName(kind), this, [this, kind] {
            m_selection.setCurrentCurve(m_editor.addCurve(kind));
        });
    m_add->setMenu(kinds);
    m_remove = button(tr("−"), tr("Delete the selected curves"), this);
    m_up = button(tr("▲"), tr("Move the curve up (drawn earlier)"), this);
    m_down = button(tr("▼"), tr("Move the curve down (drawn later, on top)"), this);
    auto* buttons = new QHBoxLayout;
    buttons->setContentsMargins(0, 0, 0, 0);
    for (QToolButton* b : {m_add, m_remove, m_up, m_down})
        buttons->addWidget(b);
    buttons->addStretch();
    auto* layout = new QVBoxLayout(this);
    layout->setContentsMargins(2, 2, 2, 2);
    layout->addWidget(m_list);
    layout->addLayout(buttons);

    connect(m_remove, &QToolButton::clicked, this, [this] { m_editor.removeCurves(m_selection.curves()); });
    connect(m_up, &QToolButton::clicked, this, [this] {
        m_editor.moveCurve(m_selection.currentCurve(), m_document.rowOf(m_selection.currentCurve()) - 1);
    });
    connect(m_down, &QToolButton::clicked, this, [this] {
        m_editor.moveCurve(m_selection.currentCurve(), m_document.rowOf(m_selection.currentCurve()) + 1);
    });
    connect(m_list->selectionModel(), &QItemSelectionModel::currentChanged, this, [this](const QModelIndex& index) {
        // with Ctrl or Shift the rows' selection changes next, and says which curves (and the current)
        if (index.isValid() && !m_syncing && !(QGuiApplication::keyboardModifiers() & (Qt::ControlModifier | Qt::ShiftModifier)))
            m_selection.setCurrentCurve(m_model->idAt(index.row()));
    });
    connect(m_list->selectionModel(), &QItemSelectionModel::selectionChanged, this, [this] {
        if (m_syncing)
            return;
        std::vector<model::CurveId> ids;
        for (const QModelIndex& index : m_list->selectionModel()->selectedRows())
            ids.push_back(m_model->idAt(index.row()));
        if (ids.empty())
            return;
        const model::CurveId current = m_model->idAt(m_list->currentIndex().row());
        m_selection.selectCurves(std::move(ids));
        if (std::find(m_selection.curves().begin(), m_selection.curves().end(), current) != m_selection.curves().end())
            m_selection.setCurrentCurve(current);
    });
    connect(&selection, &model::Selection::currentCurveChanged, this, &CurvesPanel::syncCurrentRow);
    connect(&selection, &model::Selection::curvesSelectionChanged, this, &CurvesPanel::syncCurrentRow);
    connect(m_model, &QAbstractItemModel::rowsInserted, this, &CurvesPanel::syncCurrentRow);
    connect(m_model, &QAbstractItemModel::rowsRemoved, this, &CurvesPanel::syncCurrentRow);
    connect(m_model, &QAbstractItemModel::rowsMoved, this, &CurvesPanel::syncCurrentRow);
    connect(m_model, &QAbstractItemModel::modelReset, this, &CurvesPanel::syncCurrentRow);
    syncCurrentRow();
}

void CurvesPanel::syncCurrentRow()
{
    // the list shows the selection's whole curves, with the current curve as its current row
    const QScopedValueRollback guard(m_syncing, true);
    QItemSelection rows;
    for (model::CurveId id : m_selection.curves())
        if (const QModelIndex index = m_model->indexOf(id); index.isValid())
            rows.select(index, index);
    QItemSelectionModel* model = m_list->selectionModel();
    if (rows != model->selection())
        model->select(rows, QItemSelectionModel::ClearAndSelect);
    const QModelIndex current = m_model->indexOf(m_selection.currentCurve());
    if (current != m_list->currentIndex())
        model->setCurrentIndex(current, QItemSelectionModel::NoUpdate);
    updateButtons();
}

void CurvesPanel::updateButtons()
{
    const int row = m_document.rowOf(m_selection.currentCurve());
    m_remove->setEnabled(row >= 0);
    m_up->setEnabled(row > 0);
    m_down->setEnabled(row >= 0 && row + 1 < m_document.curveCount());
}

}  // namespace curves::app
