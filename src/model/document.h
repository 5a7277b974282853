#pragma once
// The curve document: the project, each curve's solved geometry, and the undo stack through which
// every change passes. The raw mutators below are for commands only; views and panels read through
// const Document& and write through an Editor (model/editor.h).
// Invariants: geometry(i) is always the engine's result for curve i's current spec; a change
// re-solves only that curve, and for local kinds only the segments the moved points shape.
// Notifications are fine-grained (which curve, which point range, which properties).

#include "engine/piecewise_curve.h"
#include "model/project.h"

#include <QFlags>
#include <QObject>
#include <QUndoStack>

#include <span>

namespace curves::model {

enum class CurveChange : unsigned {
    Name = 1u << 0,
    Kind = 1u << 1,
    Closed = 1u << 2,
    Dimension = 1u << 3,
    Parameterization = 1u << 4,
    Tension = 1u << 5,
    EndConditions = 1u << 6,
    Points = 1u << 7,  // the point list as a whole (a conversion); single moves use pointsChanged
    Style = 1u << 8,
    Visibility = 1u << 9,
    Lock = 1u << 10,
    Nodes = 1u << 11,  // Bézier node types
};
Q_DECLARE_FLAGS(CurveChanges, CurveChange)

// A contiguous run of points (and their Hermite tangents or Hobby directions, the node types of
// the Bézier anchors among them, their Hobby tensions) starting at `index`. Where a Hobby spline
// keeps directions or tensions and the run brings none, its points come in free, at tension 1.
struct PointRun {
    int index = 0;
    std::vector<engine::Vec3> points, tangents;
    std::vector<engine::NodeType> nodes;
    std::vector<double> tensions;
    friend bool operator==(const PointRun&, const PointRun&) = default;
};

class Document final : public QObject {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(Document)

public:
    explicit Document(QObject* parent = nullptr);
    ~Document() override;

    [[nodiscard]] const Project& project() const noexcept { return m_project; }
    [[nodiscard]] int curveCount() const noexcept { return static_cast<int>(m_project.curves.size()); }
    [[nodiscard]] const CurveData& curveAt(int row) const { return m_project.curves[static_cast<std::size_t>(row)]; }
    [[nodiscard]] int rowOf(CurveId id) const noexcept;  // -1 when there is no such curve
    [[nodiscard]] const CurveData* curve(CurveId id) const noexcept;
    // The solved curve, or nothing when the spec cannot be solved (then problem() says why).
    [[nodiscard]] const engine::PiecewiseCurve* solved(CurveId id) const noexcept;
    [[nodiscard]] const engine::SpecError* problem(CurveId id) const noexcept;

    [[nodiscard]] QUndoStack& undoStack() noexcept { return m_undoStack; }
    [[nodiscard]] const QUndoStack& undoStack() const noexcept { return m_undoStack; }

    // New or opened document: fresh ids (never one an earlier document had, so nothing that held
    // an old id can mistake a new curve for it), an empty undo stack, modelReset().
    void reset(Project project);
    [[nodiscard]] CurveId allocateId() noexcept { return CurveId{m_nextId++}; }

    // Before a drag of curve `id`: its solved geometry keeps what makes every move of the drag
    // local (a natural or function spline's tangents: engine/global_window.h). Nothing a view
    // sees changes, so nothing is announced.
    void prepareEdits(CurveId id);
    // A live edit (a drag, model/point_drag.h) of curve `id` begins or ends: until it ends only
    // that curve is expected to change, which a view may use to keep a picture of the others.
    // Nothing in the document changes; liveEditBegan/liveEditEnded say so.
    void beginLiveEdit(CurveId id);
    void endLiveEdit(CurveId id);

    // --- raw mutators, for commands only -------------------------------------------------------
    void insertCurve(CurveData curve, int row);
    [[nodiscard]] CurveData takeCurve(CurveId id);
    void moveCurve(CurveId id, int toRow);
    void setPoints(CurveId id, std::span<const int> indices, std::span<const engine::Vec3> points);
    void setTangents(CurveId id, std::span<const int> indices, std::span<const engine::Vec3> tangents);
    // Runs in ascending order of their final indices; the curve is re-solved once. Up to
    // maxNotifiedRuns runs are announced one by one (pointsInserted/pointsRemoved), more as one
    // curveChanged(Points).
    void insertPoints(CurveId id, std::span<const PointRun> runs);
    void removePoints(CurveId id, std::span<const PointRun> runs);
    static constexpr int maxNotifiedRuns = 8;
    void setSpec(CurveId id, engine::CurveSpec spec);
    void setNodes(CurveId id, std::vector<engine::NodeType> nodes);  // Bézier node types: no re-solve
    void setName(CurveId id, QString name);
    void setStyle(CurveId id, CurveStyle style);
    void setVisible(CurveId id, bool visible);
    void setLocked(CurveId id, bool locked);
    void setUnits(Units units);
    void setTitle(QString title);
    void setProperties(CurveId id, const CurveProperties& properties);

signals:
    void modelAboutToBeReset();
    void modelReset();
    void curveAboutToBeInserted(int row);
    void curveInserted(curves::model::CurveId id, int row);
    void curveAboutToBeRemoved(curves::model::CurveId id, int row);
    void curveRemoved(curves::model::CurveId id, int row);
    void curveAboutToBeMoved(curves::model::CurveId id, int from, int to);
    void curveMoved(curves::model::CurveId id, int from, int to);
    void pointsChanged(curves::model::CurveId id, int first, int last);  // coordinates or tangents
    // Point insertions and removals; the geometry is re-solved after them (then geometryChanged).
    void pointsAboutToBeInserted(curves::model::CurveId id, int first, int count);
    void pointsInserted(curves::model::CurveId id, int first, int count);
    void pointsAboutToBeRemoved(curves::model::CurveId id, int first, int count);
    void pointsRemoved(curves::model::CurveId id, int first, int count);
    void curveChanged(curves::model::CurveId id, curves::model::CurveChanges changes);
    // Segments [first, first + count) (wrapping on closed curves) were re-solved, or the curve
    // became unsolvable or solvable again (then first = 0 and count covers every segment).
    void geometryChanged(curves::model::CurveId id, int firstSegment, int segmentCount);
    void documentPropertiesChanged();  // units or title
    void liveEditBegan(curves::model::CurveId id);
    void liveEditEnded(curves::model::CurveId id);

private:
    [[nodiscard]] int requireRow(CurveId id) const;  // asserts; -1 in release builds if missing
    template <typename T>
    void setAttribute(CurveId id, T CurveData::*field, T value, CurveChange change);
    // Points or tangents at `indices` take `values`; the curve re-solves the range they span.
    void assignAt(CurveId id, std::vector<engine::Vec3> engine::CurveSpec::*list, std::span<const int> indices,
                  std::span<const engine::Vec3> values);
    void resolveAll(int row);
    void resolvePoints(int row, int firstPoint, int lastPoint);
    void indexRows(int first, int last);  // m_rowOfId for the curves at rows [first, last)

    Project m_project;
    std::vector<engine::BuildResult> m_geometry;  // parallel to m_project.curves
    quint64 m_nextId = 1;
    // rowOf() in O(1): the row of the curve with id m_idBase + k, or -1. Every id a curve of this
    // document has was allocated since reset(), which sets m_idBase, so the table stays compact.
    std::vector<int> m_rowOfId;
    quint64 m_idBase = 1;
    QUndoStack m_undoStack;  // last: destroyed first, while the commands' Document still exists
};

}  // namespace curves::model

Q_DECLARE_OPERATORS_FOR_FLAGS(curves::model::CurveChanges)
Q_DECLARE_METATYPE(curves::model::CurveChanges)
