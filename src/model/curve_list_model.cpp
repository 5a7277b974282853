#include "model/curve_list_model.h"

#include "model/curve_status.h"

#include "model/editor.h"
#include "model/kind_names.h"

namespace curves::model {

CurveListModel::CurveListModel(const Document& document, Editor& editor, QObject* parent)
    : QAbstractListModel(parent), m_document(document), m_editor(editor)
{
    connect(&document, &Document::modelAboutToBeReset, this, [this] { beginResetModel(); });
    connect(&document, &Document::modelReset, this, [this] { endResetModel(); });
    connect(&document, &Document::curveAboutToBeInserted, this, [this](int row) { beginInsertRows({}, row, row); });
    connect(&document, &Document::curveInserted, this, [this] { endInsertRows(); });
    connect(&document, &Document::curveAboutToBeRemoved, this,
            [this](CurveId, int row) { beginRemoveRows({}, row, row); });
    connect(&document, &Document::curveRemoved, this, [this] { endRemoveRows(); });
    connect(&document, &Document::curveAboutToBeMoved, this, [this](CurveId, int from, int to) {
        beginMoveRows({}, from, from, {}, to > from ? to + 1 : to);
    });
    connect(&document, &Document::curveMoved, this, [this] { endMoveRows(); });
    connect(&document, &Document::curveChanged, this, [this](CurveId id) {
        const QModelIndex i = indexOf(id);
        emit dataChanged(i, i);
    });
    connect(&document, &Document::geometryChanged, this, [this](CurveId id) {
        const QModelIndex i = indexOf(id);
        emit dataChanged(i, i, {ProblemRole, Qt::ToolTipRole});
    });
}

int CurveListModel::rowCount(const QModelIndex& parent) const
{
    return parent.isValid() ? 0 : m_document.curveCount();
}

CurveId CurveListModel::idAt(int row) const
{
    return row >= 0 && row < m_document.curveCount() ? m_document.curveAt(row).id : CurveId{};
}

QModelIndex CurveListModel::indexOf(CurveId id) const
{
    const int row = m_document.rowOf(id);
    return row < 0 ? QModelIndex() : index(row);
}

QVariant CurveListModel::data(const QModelIndex& index, int role) const
{
    if (!index.isValid() || index.row() >= m_document.curveCount())
        return {};
    const CurveData& c = m_document.curveAt(index.row());
    const CurveStatus status = curveStatus(m_document, c.id);
    const bool invalid = status.kind == CurveStatus::Kind::Invalid;
    switch (role) {
    case Qt::DisplayRole:
    case Qt::EditRole: return c.name;
    case Qt::DecorationRole:
    case ColorRole: return c.style.color;
    case Qt::ToolTipRole:
        return status.kind != CurveStatus::Kind::Drawn ? status.text
                                                        : tr("%1, %2 points").arg(kindDisplayName(c.spec.kind)).arg(c.spec.points.size());
    case IdRole: return QVariant::fromValue(c.id.value);
    case KindRole: return kindDisplayName(c.spec.kind);
    case VisibleRole: return c.visible;
    case LockedRole: return c.locked;
    case ProblemRole: return invalid ? status.text : QString();
    default: return {};
    }
}

bool CurveListModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    const CurveId id = idAt(index.row());
    if (!id.isValid())
        return false;
    switch (role) {
    case Qt::EditRole: return m_editor.renameCurve(id, value.toString());
    case VisibleRole: return m_editor.setVisible(id, value.toBool());
    case LockedRole: return m_editor.setLocked(id, value.toBool());
    case ColorRole: {
        CurveStyle style = m_document.curve(id)->style;
        style.color = value.value<QColor>();
        return style.color.isValid() && m_editor.setStyle(id, style);
    }
    default: return false;
    }
}

Qt::ItemFlags CurveListModel::flags(const QModelIndex& index) const
{
    return index.isValid() ? Qt::ItemIsSelectable | Qt::ItemIsEnabled | Qt::ItemIsEditable : Qt::NoItemFlags;
}

QHash<int, QByteArray> CurveListModel::roleNames() const
{
    QHash<int, QByteArray> names = QAbstractListModel::roleNames();
    names.insert({{IdRole, "curveId"}, {KindRole, "kind"}, {VisibleRole, "visible"}, {LockedRole, "locked"},
                  {ColorRole, "color"}, {ProblemRole, "problem"}});
    return names;
}

}  // namespace curves::model
