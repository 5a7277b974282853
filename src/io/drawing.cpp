#include "io/drawing.h"

#include "engine/analysis.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>

namespace curves::io {

namespace {
QString tr(const char* text)
{
    return QCoreApplication::translate("Drawing", text);
}
}  // namespace

Drawing collectDrawing(const model::Project& project, const ExportOptions& options)
{
    Drawing d;
    d.title = project.title;
    d.view = options.view;
    const bool projected = options.view != engine::StandardView::Top;  // Top is the identity: no arithmetic
    const engine::ViewOrientation orientation = engine::standardOrientation(options.view);
    d.units = project.units;
    engine::Box bounds;
    double widest = 0.0;
    for (const model::CurveData& c : project.curves) {
        const bool chosen = options.curves == ExportOptions::Curves::All ||
                            (options.curves == ExportOptions::Curves::Visible && c.visible) ||
                            (options.curves == ExportOptions::Curves::Selected &&
                             std::find(options.selected.begin(), options.selected.end(), c.id) != options.selected.end());
        if (!chosen)
            continue;
        engine::PieceSourceResult made = engine::PieceSource::make(c.spec);
        auto* source = std::get_if<engine::PieceSource>(&made);
        if (!source || source->empty()) {
            const auto* e = std::get_if<engine::SpecError>(&made);
            d.notes << tr("%1 is left out: %2").arg(c.name, e ? QString::fromStdString(e->describe()) : tr("it has no segments"));
            continue;
        }
        DrawnCurve drawn;
        drawn.name = c.name;
        drawn.color = c.style.color;
        drawn.width = c.style.width;
        drawn.closed = c.spec.closed;
        drawn.exact = source->isExact();
        drawn.approximationError = source->approximationError();
        drawn.source = std::move(*source);
        if (projected)
            drawn.view = orientation;
        if (options.controlPoints)
            drawn.controlPoints = projected ? engine::viewed(c.spec.points, orientation) : c.spec.points;
        drawn.forEachBlock([&](std::span<const engine::CubicBezier> block) {  // the bounds, and whether it is flat
            bounds.include(engine::boundingBox(block));
            for (const engine::CubicBezier& z : block)
                drawn.planar = drawn.planar && z.p0.z() == 0 && z.c1.z() == 0 && z.c2.z() == 0 && z.p3.z() == 0;
        });
        if (!drawn.exact)
            d.notes << tr("%1 is a polynomial of degree above 3, exported as cubic pieces within %2 %3 of it")
                           .arg(c.name).arg(drawn.approximationError, 0, 'g', 3).arg(model::unitsName(project.units));
        bounds.include(engine::boundingBox(std::span<const engine::Vec3>(drawn.controlPoints)));
        widest = std::max(widest, c.style.width);
        d.curves.push_back(std::move(drawn));
    }
    if (d.curves.empty())
        return d;
    // half the widest stroke, and room for the control point markers (0.4% of the diagonal)
    const engine::Vec3 extent = bounds.max - bounds.min;
    const double pad = std::max(widest / 2.0, options.controlPoints ? 0.006 * std::hypot(extent.x(), extent.y()) : 0.0);
    d.minX = bounds.min.x() - pad;
    d.minY = bounds.min.y() - pad;
    d.maxX = bounds.max.x() + pad;
    d.maxY = bounds.max.y() + pad;
    return d;
}

std::vector<engine::CubicBezier> DrawnCurve::pieces() const
{
    std::vector<engine::CubicBezier> all;
    all.reserve(pieceCount());
    forEachBlock([&](std::span<const engine::CubicBezier> block) { all.insert(all.end(), block.begin(), block.end()); });
    return all;
}

engine::Vec3 DrawnCurve::start() const
{
    std::vector<engine::CubicBezier> first;
    source.piecesInto(0, 1, first);
    return view ? view->apply(first.front().p0) : first.front().p0;
}

QString viewDisplayName(engine::StandardView view)
{
    switch (view) {
    case engine::StandardView::Top: return tr("Top (x–y)");
    case engine::StandardView::Front: return tr("Front (x–z)");
    case engine::StandardView::Right: return tr("Right (y–z)");
    case engine::StandardView::Iso: return tr("Isometric");
    }
    return {};
}

QSizeF pageSizeMm(ExportOptions::Page page, bool landscape)
{
    QSizeF s;
    switch (page) {
    case ExportOptions::Page::A4: s = {210, 297}; break;
    case ExportOptions::Page::A3: s = {297, 420}; break;
    case ExportOptions::Page::Letter: s = {215.9, 279.4}; break;
    case ExportOptions::Page::Drawing: return {};
    }
    return landscape ? s.transposed() : s;
}

}  // namespace curves::io
