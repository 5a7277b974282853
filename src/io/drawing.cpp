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
    d.units = project.units;
    double x0 = 1e300, y0 = 1e300, x1 = -1e300, y1 = -1e300, widest = 0.0;
    for (const model::CurveData& c : project.curves) {
        const bool chosen = options.curves == ExportOptions::Curves::All ||
                            (options.curves == ExportOptions::Curves::Visible && c.visible) ||
                            (options.curves == ExportOptions::Curves::Selected &&
                             std::find(options.selected.begin(), options.selected.end(), c.id) != options.selected.end());
        if (!chosen)
            continue;
        const engine::BuildResult built = engine::PiecewiseCurve::build(c.spec);
        const auto* curve = std::get_if<engine::PiecewiseCurve>(&built);
        if (!curve || curve->bezier().empty()) {
            const auto* e = std::get_if<engine::SpecError>(&built);
            d.notes << tr("%1 is left out: %2").arg(c.name, e ? QString::fromStdString(e->describe()) : tr("it has no segments"));
            continue;
        }
        DrawnCurve drawn{c.name, c.style.color, c.style.width, c.spec.closed, curve->isExact(), curve->approximationError(),
                         curve->bezier(), options.controlPoints ? c.spec.points : std::vector<engine::Vec3>{}};
        if (!drawn.exact)
            d.notes << tr("%1 is a polynomial of degree above 3, exported as cubic pieces within %2 %3 of it")
                           .arg(c.name).arg(drawn.approximationError, 0, 'g', 3).arg(model::unitsName(project.units));
        const engine::Box box = engine::boundingBox(*curve);
        x0 = std::min(x0, box.min.x());
        y0 = std::min(y0, box.min.y());
        x1 = std::max(x1, box.max.x());
        y1 = std::max(y1, box.max.y());
        for (const engine::Vec3& p : drawn.controlPoints) {
            x0 = std::min(x0, p.x());
            y0 = std::min(y0, p.y());
            x1 = std::max(x1, p.x());
            y1 = std::max(y1, p.y());
        }
        widest = std::max(widest, c.style.width);
        d.curves.push_back(std::move(drawn));
    }
    if (d.curves.empty())
        return d;
    // half the widest stroke, and room for the control point markers (0.4% of the diagonal)
    const double pad = std::max(widest / 2.0, options.controlPoints ? 0.006 * std::hypot(x1 - x0, y1 - y0) : 0.0);
    d.minX = x0 - pad;
    d.minY = y0 - pad;
    d.maxX = x1 + pad;
    d.maxY = y1 + pad;
    return d;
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
