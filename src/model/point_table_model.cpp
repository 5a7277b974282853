#include "model/point_table_model.h"

#include "model/editor.h"

namespace curves::model {

PointTableModel::PointTableModel(const Document& document, Editor& editor, QObject* parent)
    : QAbstractTableModel(parent), m_document(document), m_editor(editor)
{
    // the curve shown after a reset is set by whoever follows the selection, possibly while the
    // reset is still under way (then setCurve only records it)
    connect(&document, &Document::modelAboutToBeReset, this, [this] {
        m_resetting = true;
        m_curve = {};
        beginResetModel();
    });
    connect(&document, &Document::modelReset, this, [this] {
        m_resetting = false;
        endResetModel();
    });
    connect(&document, &Document::pointsChanged, this, [this](CurveId id, int first, int last) {
        if (id == m_curve)
            emit dataChanged(index(first, 0), index(last, columnCount() - 1));
    });
    connect(&document, &Document::pointsAboutToBeInserted, this, [this](CurveId id, int first, int count) {
        if (id == m_curve)
            beginInsertRows({}, first, first + count - 1);
    });
    connect(&document, &Document::pointsInserted, this, [this](CurveId id) {
        if (id == m_curve)
            endInsertRows();
    });
    connect(&document, &Document::pointsAboutToBeRemoved, this, [this](CurveId id, int first, int count) {
        if (id == m_curve)
            beginRemoveRows({}, first, first + count - 1);
    });
    connect(&document, &Document::pointsRemoved, this, [this](CurveId id) {
        if (id == m_curve)
            endRemoveRows();
    });
    connect(&document, &Document::curveChanged, this, [this](CurveId id, CurveChanges changes) {
        if (changes & (CurveChange::Points | CurveChange::Kind | CurveChange::Dimension | CurveChange::Lock))
            resetIfOurs(id);
    });
    connect(&document, &Document::curveAboutToBeRemoved, this, [this](CurveId id) {
        if (id == m_curve)
            setCurve({});
    });
}

void PointTableModel::setCurve(CurveId id)
{
    if (id == m_curve)
        return;
    if (m_resetting) {
        m_curve = id;
        return;
    }
    beginResetModel();
    m_curve = id;
    endResetModel();
}

void PointTableModel::resetIfOurs(CurveId id)
{
    if (id != m_curve)
        return;
    beginResetModel();
    endResetModel();
}

const CurveData* PointTableModel::curveData() const
{
    return m_document.curve(m_curve);
}

int PointTableModel::coordinateColumns() const
{
    const CurveData* c = curveData();
    return c && c->spec.dimension == 3 ? 3 : 2;
}

bool PointTableModel::hasTangents() const
{
    const CurveData* c = curveData();
    return c && c->spec.kind == engine::CurveKind::Hermite;
}

int PointTableModel::rowCount(const QModelIndex& parent) const
{
    const CurveData* c = curveData();
    return parent.isValid() || !c ? 0 : static_cast<int>(c->spec.points.size());
}

int PointTableModel::columnCount(const QModelIndex& parent) const
{
    if (parent.isValid() || !curveData())
        return 0;
    return coordinateColumns() * (hasTangents() ? 2 : 1);
}

QVariant PointTableModel::data(const QModelIndex& index, int role) const
{
    const CurveData* c = curveData();
    if (!c || !index.isValid() || (role != Qt::DisplayRole && role != Qt::EditRole))
        return {};
    const int dims = coordinateColumns();
    const bool tangent = index.column() >= dims;
    const auto& source = tangent ? c->spec.tangents : c->spec.points;
    if (index.row() >= static_cast<int>(source.size()))
        return {};
    const double v = source[static_cast<std::size_t>(index.row())][index.column() % dims];
    return role == Qt::EditRole ? QVariant(v) : QVariant(QString::number(v, 'g', 8));
}

bool PointTableModel::setData(const QModelIndex& index, const QVariant& value, int role)
{
    const CurveData* c = curveData();
    if (!c || !index.isValid() || role != Qt::EditRole)
        return false;
    bool ok = false;
    const double v = value.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return false;
    const int dims = coordinateColumns();
    const bool tangent = index.column() >= dims;
    const auto row = static_cast<std::size_t>(index.row());
    engine::Vec3 p = tangent ? c->spec.tangents[row] : c->spec.points[row];
    p[index.column() % dims] = v;
    return tangent ? m_editor.moveTangent(m_curve, index.row(), p)
                   : m_editor.setPointCoordinates(m_curve, index.row(), p);
}

QVariant PointTableModel::headerData(int section, Qt::Orientation orientation, int role) const
{
    if (orientation == Qt::Vertical)
        return role == Qt::DisplayRole ? QVariant(section) : QVariant();
    static const char* const axes[] = {"x", "y", "z"};
    const int dims = coordinateColumns();
    const QString axis = QString::fromLatin1(axes[section % dims]);
    if (role == Qt::DisplayRole)
        return section < dims ? axis : QStringLiteral("m") + axis;  // m: the tangent, as in docs/engine.md
    if (role == Qt::ToolTipRole)
        return section < dims ? tr("The point's %1 coordinate").arg(axis) : tr("The tangent m = dP/dt, its %1 component").arg(axis);
    return {};
}

Qt::ItemFlags PointTableModel::flags(const QModelIndex& index) const
{
    const CurveData* c = curveData();
    if (!index.isValid() || !c)
        return Qt::NoItemFlags;
    const Qt::ItemFlags base = Qt::ItemIsSelectable | Qt::ItemIsEnabled;
    return c->locked ? base : base | Qt::ItemIsEditable;
}

}  // namespace curves::model
