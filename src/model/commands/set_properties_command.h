#pragma once
// Changes a curve's options (kind without conversion, closed, parameterization, tension, end
// conditions) without touching its points. Edits of one gesture (a tension slider drag) merge
// into one entry; a gesture that returns to the start leaves none.

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

class SetPropertiesCommand final : public QUndoCommand {
public:
    SetPropertiesCommand(Document& document, CurveId curve, const CurveProperties& to, quint64 gesture,
                         const QString& text);
    void redo() override;
    void undo() override;
    [[nodiscard]] int id() const override;
    bool mergeWith(const QUndoCommand* other) override;

private:
    Document& m_document;
    CurveId m_curve;
    CurveProperties m_from, m_to;
    quint64 m_gesture;
};

}  // namespace curves::model
