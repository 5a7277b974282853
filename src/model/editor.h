#pragma once
// The only write API for views, panels and the command line: every method builds commands and
// pushes them on the document's undo stack, with the text the History panel shows. Edits of a
// locked curve's geometry or stroke are refused (false / nothing). A drag of points is a PointDrag, pushed
// once when it ends; a slider asks for beginGesture() once and passes the id with every step, so
// its moves merge into one undo step.

#include "engine/affine_map.h"
#include "engine/split_join.h"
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
    // Several curves at the end of the list in one step `text` (an import); nameless ones get
    // "Curve N", default-coloured ones the palette's next colours.
    std::vector<CurveId> addCurves(std::vector<CurveData> curves, const QString& text);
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
    // The Bézier nodes at `points` (a handle standing for its anchor) become `type`, their
    // handles lined up (smooth) and evened out (symmetric) at once: one step.
    bool setNodeType(CurveId id, const std::vector<int>& points, engine::NodeType type);

    // options (editor_properties.cpp)
    bool convertKind(CurveId id, engine::CurveKind kind);
    bool setClosed(CurveId id, bool closed);
    bool setParameterization(CurveId id, engine::Parameterization p);
    bool setTension(CurveId id, double tension, quint64 gesture = 0);
    // A Hobby spline's direction at a point: fixed along `direction` (its length is kept for the
    // handle, not used by the curve), or free again when it is zero.
    bool setGivenDirection(CurveId id, int index, const engine::Vec3& direction);
    // A Hobby spline's tension at `points` (every point when empty), in [3/4, 10^4].
    bool setPointTensions(CurveId id, const std::vector<int>& points, double tension, quint64 gesture = 0);
    bool setEndCondition(CurveId id, bool atEnd, const engine::EndCondition& condition);
    bool setDimension(CurveId id, int dimension);
    bool reverse(CurveId id);

    // whole-curve edits (editor_shapes.cpp), each one undo step named `text` or after the curve
    enum class WhenReshaped { ConvertToBezier, TransformPoints };
    struct TransformOutcome {
        int transformed = 0, converted = 0, skipped = 0;  // skipped: locked, or graphs the map would break
    };
    // Whole curves under `map`. A curve whose kind the map would reshape (mapFit() Reshapes) is
    // converted to Bézier first or has only its points mapped, as `reshaped` says; a graph the
    // map would break is converted first, or skipped when converting was not asked for.
    TransformOutcome transformCurves(const std::vector<CurveId>& ids, const engine::AffineMap& map, const QString& text,
                                     WhenReshaped reshaped);
    // Points of one curve (Hermite tangents and a Bézier anchor's handles turn with them).
    bool transformPoints(CurveId id, std::vector<int> indices, const engine::AffineMap& map, const QString& text);
    // The curve cut at a point or a place: the first part stays this curve, the others follow it in
    // the list as "<name> part 2". Nothing when it cannot be cut there.
    struct SplitOutcome {
        std::vector<CurveId> parts;
        engine::SplitResult::Fidelity fidelity = engine::SplitResult::Fidelity::Exact;
    };
    std::optional<SplitOutcome> splitAtPoint(CurveId id, int index);
    std::optional<SplitOutcome> splitAtPlace(CurveId id, int segment, double t);
    // Two open curves of one kind into the first, by their nearest ends (graphs in x order); the
    // second goes. False, with `why`, when they cannot join.
    bool joinCurves(CurveId first, CurveId second, QString* why = nullptr);
    std::vector<CurveId> duplicateCurves(const std::vector<CurveId>& ids, const engine::Vec3& offset);
    // The curve replaced by a fit of it (engine/fit.h): kind, points and nodes, its name and style kept.
    bool replaceByFit(CurveId id, engine::CurveSpec fitted, const QString& text);

    // "Curve 3": the first such name no curve has yet
    [[nodiscard]] QString nextCurveName() const;
    // "Leaf copy", or "Leaf copy 2" when that is taken
    [[nodiscard]] QString copyName(const QString& name) const;

private:
    [[nodiscard]] bool nameTaken(const QString& name) const;
    [[nodiscard]] QString partName(const QString& name, int part) const;  // "Leaf part 2"
    std::optional<SplitOutcome> applySplit(CurveId id, engine::SplitResult split);
    [[nodiscard]] const CurveData* editable(CurveId id) const;  // null if missing or locked
    [[nodiscard]] QString curveName(CurveId id) const;

    Document& m_document;
    quint64 m_lastGesture = 0;
};

}  // namespace curves::model
