#pragma once
// What an export draws: the chosen curves of a project as their engine Bézier pieces, with style,
// control points and bounds, collected once and used by every format (SVG, PDF, PNG, DXF and
// printing), so that all of them carry the same exact geometry. The pieces are made a block at a
// time as a writer reaches them (engine/piece_source.h): a drawing of a million points holds its
// knot tangents, not its million pieces. A drawing refers to the project it was collected from,
// which must outlive it unchanged.

#include "engine/piece_source.h"
#include "engine/view_orientation.h"
#include "model/project.h"

#include <QRectF>
#include <QStringList>

#include <optional>
#include <span>
#include <vector>

namespace curves::io {

struct ExportOptions {
    enum class Curves { Visible, All, Selected };
    enum class Page { Drawing, A4, A3, Letter };  // Drawing: a page the size of the drawing
    Curves curves = Curves::Visible;
    std::vector<model::CurveId> selected;  // for Curves::Selected
    bool controlPoints = false;            // a layer with the control points and polygon
    Page page = Page::Drawing;
    bool landscape = false;
    double marginMm = 10.0;
    bool fitToPage = false;  // false: true scale, 1 document mm per mm of paper
    double dpi = 300.0;      // raster: resolution...
    int pixelWidth = 0;      // ...or a width in pixels (0: from dpi), the height following the drawing
    bool transparent = false;
    // The view drawn (SVG, PDF, PNG, print): the orthographic projection of the curves, exact
    // (the projected control points). DXF ignores it and keeps the true 3-D curves.
    engine::StandardView view = engine::StandardView::Top;
    // DXF: how curves are written. One SPLINE per Bézier piece is exact in every reader (LibreCAD
    // and QCAD ignore a SPLINE's knots and round a curve's corners); one SPLINE per curve keeps a
    // curve one entity; a polyline within a tolerance serves CAM tools that take no splines.
    enum class DxfCurves { SplinePerPiece, SplinePerCurve, Polyline };
    DxfCurves dxfCurves = DxfCurves::SplinePerPiece;
    double dxfToleranceMm = 0.01;  // Polyline: the largest distance from the curve
};

struct DrawnCurve {
    QString name;
    QColor color;
    double width = 0.35;  // document units
    bool closed = false;
    bool exact = true;    // false: a polynomial above degree 3, drawn within approximationError
    bool planar = true;   // every piece lies in z = 0 of the view
    double approximationError = 0.0;
    engine::PieceSource source;                     // the pieces, in the curve's own coordinates
    std::optional<engine::ViewOrientation> view;    // how they are seen (none: as they are, the top view)
    std::vector<engine::Vec3> controlPoints;        // in the view

    [[nodiscard]] std::size_t pieceCount() const noexcept { return source.size(); }
    // Calls visit(std::span<const engine::CubicBezier>) with consecutive blocks of the pieces in the
    // view, first to last (a curve has at least one piece).
    template <typename Visit>
    void forEachBlock(Visit&& visit) const
    {
        if (!view) {
            source.forEachBlock(visit);
            return;
        }
        std::vector<engine::CubicBezier> seen;
        source.forEachBlock([&](std::span<const engine::CubicBezier> block) {
            seen.resize(block.size());
            for (std::size_t i = 0; i < block.size(); ++i)
                seen[i] = view->apply(block[i]);
            visit(std::span<const engine::CubicBezier>(seen));
        });
    }
    // Calls visit(const engine::CubicBezier&) for every piece in the view, in order.
    template <typename Visit>
    void forEachPiece(Visit&& visit) const
    {
        forEachBlock([&](std::span<const engine::CubicBezier> block) {
            for (const engine::CubicBezier& z : block)
                visit(z);
        });
    }
    // Every piece at once (small drawings and tests; writers stream them).
    [[nodiscard]] std::vector<engine::CubicBezier> pieces() const;
    // Where the first piece starts.
    [[nodiscard]] engine::Vec3 start() const;
};

// The axes a view shows, as in the export dialog: "Top (x–y)", "Isometric".
[[nodiscard]] QString viewDisplayName(engine::StandardView view);

struct Drawing {
    QString title;
    engine::StandardView view = engine::StandardView::Top;  // pieces and points are in its coordinates
    model::Units units = model::Units::Millimetres;
    std::vector<DrawnCurve> curves;
    // In document units, y up: the curves' tight bounds, grown by half the widest stroke.
    double minX = 0, minY = 0, maxX = 0, maxY = 0;
    QStringList notes;  // curves left out (unsolvable) and approximations, for the user
    [[nodiscard]] double width() const { return maxX - minX; }
    [[nodiscard]] double height() const { return maxY - minY; }
    [[nodiscard]] bool empty() const { return curves.empty(); }
};

// The drawing refers to `project`'s curves: use it while the project lives, unchanged.
[[nodiscard]] Drawing collectDrawing(const model::Project& project, const ExportOptions& options);

// Page size in millimetres for a page option, or nothing for Page::Drawing.
[[nodiscard]] QSizeF pageSizeMm(ExportOptions::Page page, bool landscape);

}  // namespace curves::io
