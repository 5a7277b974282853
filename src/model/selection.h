#pragma once
// What the user has selected: the current curve, a set of its points, and curves selected as
// wholes (rows of the Curves panel, Ctrl+click on the canvas) for commands on several curves. Selection is not an
// edit (it never enters the undo stack), as in CAD programs. It follows the document: points
// inserted or removed shift the selected indices, and a removed curve drops out.

#include "model/document.h"

#include <QObject>

#include <vector>

namespace curves::model {

class Selection final : public QObject {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(Selection)

public:
    enum class Mode { Replace, Add, Toggle };

    explicit Selection(const Document& document, QObject* parent = nullptr);

    [[nodiscard]] CurveId currentCurve() const noexcept { return m_current; }
    void setCurrentCurve(CurveId id);

    // Selected points of the current curve, ascending.
    [[nodiscard]] const std::vector<int>& points() const noexcept { return m_points; }
    [[nodiscard]] bool isSelected(int index) const;
    void selectPoints(std::vector<int> indices, Mode mode = Mode::Replace);
    void selectAllPoints();
    void clearPoints();

    // Whole curves, in document order; the current curve is one of them unless none is selected.
    [[nodiscard]] const std::vector<CurveId>& curves() const noexcept { return m_curves; }
    // Replaces them (ids of missing curves are dropped); the current curve stays current if among
    // them, else the first becomes current.
    void selectCurves(std::vector<CurveId> ids);
    void toggleCurve(CurveId id);

    // What a shape command (Transform, its tool, Flip) acts on: several whole curves, else the
    // selected points of the current curve, else the current curve.
    struct ShapeTarget {
        std::vector<CurveId> curves;  // whole curves, or
        CurveId pointsOf;             // the curve whose `points` move
        std::vector<int> points;
    };
    [[nodiscard]] ShapeTarget shapeTarget() const;

signals:
    void currentCurveChanged(curves::model::CurveId id);
    void pointsSelectionChanged();
    void curvesSelectionChanged();

private:
    void onPointsInserted(CurveId id, int first, int count);
    void onPointsRemoved(CurveId id, int first, int count);
    void setPoints(std::vector<int> sortedUnique);
    void setCurves(std::vector<CurveId> inDocumentOrder);

    const Document& m_document;
    CurveId m_current;
    std::vector<int> m_points;
    std::vector<CurveId> m_curves;
};

}  // namespace curves::model
