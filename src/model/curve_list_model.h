#pragma once
// The document's curves as a list model for the Curves panel: one row per curve, in document
// order. Edits through setData (name, visibility, lock, colour) go through the Editor.

#include "model/document.h"

#include <QAbstractListModel>

namespace curves::model {

class Editor;

class CurveListModel final : public QAbstractListModel {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(CurveListModel)

public:
    enum Role {
        IdRole = Qt::UserRole + 1,  // quint64
        KindRole,                   // display name of the kind
        VisibleRole,
        LockedRole,
        ColorRole,    // QColor
        ProblemRole,  // why the curve cannot be drawn, or empty
    };

    CurveListModel(const Document& document, Editor& editor, QObject* parent = nullptr);

    [[nodiscard]] int rowCount(const QModelIndex& parent = {}) const override;
    [[nodiscard]] QVariant data(const QModelIndex& index, int role) const override;
    bool setData(const QModelIndex& index, const QVariant& value, int role) override;
    [[nodiscard]] Qt::ItemFlags flags(const QModelIndex& index) const override;
    [[nodiscard]] QHash<int, QByteArray> roleNames() const override;

    [[nodiscard]] CurveId idAt(int row) const;
    [[nodiscard]] QModelIndex indexOf(CurveId id) const;

private:
    const Document& m_document;
    Editor& m_editor;
};

}  // namespace curves::model
