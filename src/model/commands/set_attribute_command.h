#pragma once
// Sets one attribute of a curve that is not geometry: its name, style, visibility, lock or
// Bézier node types. One template for them all, since they differ only in the field they touch.

#include "model/document.h"

#include <QUndoCommand>

namespace curves::model {

template <typename T>
class SetAttributeCommand final : public QUndoCommand {
public:
    using Getter = T (*)(const CurveData&);
    using Setter = void (Document::*)(CurveId, T);

    SetAttributeCommand(Document& document, CurveId curve, Getter get, Setter set, T to, const QString& text,
                        QUndoCommand* parent = nullptr)
        : QUndoCommand(text, parent), m_document(document), m_curve(curve), m_set(set),
          m_from(get(*document.curve(curve))), m_to(std::move(to))
    {
        setObsolete(m_from == m_to);
    }
    void redo() override { (m_document.*m_set)(m_curve, m_to); }
    void undo() override { (m_document.*m_set)(m_curve, m_from); }

private:
    Document& m_document;
    CurveId m_curve;
    Setter m_set;
    T m_from, m_to;
};

namespace attribute {
inline QString name(const CurveData& c) { return c.name; }
inline CurveStyle style(const CurveData& c) { return c.style; }
inline bool visible(const CurveData& c) { return c.visible; }
inline bool locked(const CurveData& c) { return c.locked; }
inline std::vector<engine::NodeType> nodes(const CurveData& c) { return c.spec.nodes; }
}  // namespace attribute

}  // namespace curves::model
