#pragma once
// One curve's points as a table for the Points panel: rows are points (vertical header: the
// 0-based index, as in file paths and messages), columns x, y (z for a 3-D curve) and, for a
// Hermite curve, the tangent components. Cells are editable; every edit goes through the Editor.

#include "model/document.h"

#include <QAbstractTableModel>

namespace curves::model {

class Editor;

class PointTableModel final : public QAbstractTableModel {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PointTableModel)

public:
    PointTableModel(const Document& document, Editor& editor, QObject* parent = nullptr);

    void setCurve(CurveId id);
    [[nodiscard]] CurveId curve() const noexcept { return m_curve; }

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] int columnCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    [[nodiscard]] QVariant headerData(int section, Qt::Orientation orientation, int role) const override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;

private:
    [[nodiscard]] const CurveData* curveData() const;
    [[nodiscard]] int coordinateColumns() const;  // 2 or 3
    [[nodiscard]] bool hasTangents() const;
    void resetIfOurs(CurveId id);

    const Document& m_document;
    Editor& m_editor;
    CurveId m_curve;
    bool m_resetting = false;
};

}  // namespace curves::model
