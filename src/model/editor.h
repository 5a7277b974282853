#pragma once
// The only write API for views, panels and the command line: every method builds commands and
// pushes them on the document's undo stack, with the text the History panel shows. Edits of a
// locked curve's geometry or stroke are refused (false / nothing). A drag of points is a PointDrag, pushed
// once when it ends; a slider asks for beginGesture() once and passes the id with every step, so
// its moves merge into one undo step.

#include "model/document.h"

#include <memory>
#include <optional>
#include <vector>

namespace curves::model {

class PointDrag;

class Editor {
public:
    explicit Editor(Document& document) : m_document(document) {}

    [[nodiscard]] Document& document() noexcept { return m_document; }
    [[nodiscard]] quint64 beginGesture() noexcept { return ++m_lastGesture; }

    // curves
    CurveId addCurve(engine::CurveKind kind, std::vector<engine::Vec3> points = {}, int row = -1);
    CurveId addCurve(CurveData curve, int row = -1);
    void removeCurves(const std::vector<CurveId>& ids);
    bool renameCurve(CurveId id, const QString& name);
    bool moveCurve(CurveId id, int toRow);
    bool setStyle(CurveId id, const CurveStyle& style);
    bool setVisible(CurveId id, bool visible);
    bool setLocked(CurveId id, bool locked);
    bool setDocumentProperties(Units units, const QString& title);

    // points (editor_points.cpp)
    bool appendPoint(CurveId id, const engine::Vec3& p);
    bool insertPoint(CurveId id, int index, const engine::Vec3& p);
    std::optional<int> insertPointOnCurve(CurveId id, int segment, double t);
    bool movePoints(CurveId id, std::vector<int> indices, std::vector<engine::Vec3> to);
    bool setPointCoordinates(CurveId id, int index, const engine::Vec3& p);
    bool moveTangent(CurveId id, int index, const engine::Vec3& tangent);
    // A live drag (model/point_drag.h), or nothing for a locked curve or bad indices.
    [[nodiscard]] std::unique_ptr<PointDrag> beginPointDrag(CurveId id, std::vector<int> indices);
    [[nodiscard]] std::unique_ptr<PointDrag> beginTangentDrag(CurveId id, int index);
    bool deletePoints(CurveId id, std::vector<int> indices);

    // options (editor_properties.cpp)
    bool convertKind(CurveId id, engine::CurveKind kind);
    bool setClosed(CurveId id, bool closed);
    bool setParameterization(CurveId id, engine::Parameterization p);
    bool setTension(CurveId id, double tension, quint64 gesture = 0);
    bool setEndCondition(CurveId id, bool atEnd, const engine::EndCondition& condition);
    bool setDimension(CurveId id, int dimension);
    bool reverse(CurveId id);

    // "Curve 3": the first such name no curve has yet
    [[nodiscard]] QString nextCurveName() const;
    // "Leaf copy", or "Leaf copy 2" when that is taken
    [[nodiscard]] QString copyName(const QString& name) const;

private:
    [[nodiscard]] bool nameTaken(const QString& name) const;
    [[nodiscard]] const CurveData* editable(CurveId id) const;  // null if missing or locked
    [[nodiscard]] QString curveName(CurveId id) const;

    Document& m_document;
    quint64 m_lastGesture = 0;
};

}  // namespace curves::model
