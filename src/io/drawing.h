#pragma once
// What an export draws: the chosen curves of a project as their engine Bézier pieces, with style,
// control points and bounds, collected once and used by every format (SVG, PDF, PNG, DXF and
// printing), so that all of them carry the same exact geometry.

#include "engine/bezier.h"
#include "engine/view_orientation.h"
#include "model/project.h"

#include <QRectF>
#include <QStringList>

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
    double approximationError = 0.0;
    std::vector<engine::CubicBezier> pieces;
    std::vector<engine::Vec3> controlPoints;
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

[[nodiscard]] Drawing collectDrawing(const model::Project& project, const ExportOptions& options);

// Page size in millimetres for a page option, or nothing for Page::Drawing.
[[nodiscard]] QSizeF pageSizeMm(ExportOptions::Page page, bool landscape);

}  // namespace curves::io
