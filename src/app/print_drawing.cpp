#include "app/print_drawing.h"

#include "engine/analysis.h"

#include <QCoreApplication>
#include <QPainter>
#include <QPainterPath>
#include <QPrinter>

namespace curves::app {

void printDrawing(QPrinter& printer, const model::Project& project, const QString& fileName)
{
    QPainter painter(&printer);
    if (!painter.isActive())
        return;
    const double dotsPerMm = printer.resolution() / 25.4;
    const double unit = model::millimetresPerUnit(project.units);
    const QRectF page = printer.pageLayout().paintRectPixels(printer.resolution());
    struct Drawn {
        QPainterPath path;
        const model::CurveData* data;
    };
    std::vector<Drawn> drawn;
    QRectF bounds;
    for (const model::CurveData& c : project.curves) {
        if (!c.visible)
            continue;
        const engine::BuildResult r = engine::PiecewiseCurve::build(c.spec);
        const auto* curve = std::get_if<engine::PiecewiseCurve>(&r);
        if (!curve || curve->bezier().empty())
            continue;
        QPainterPath path;
        path.moveTo(curve->bezier().front().p0.x(), -curve->bezier().front().p0.y());
        for (const engine::CubicBezier& z : curve->bezier())
            path.cubicTo(z.c1.x(), -z.c1.y(), z.c2.x(), -z.c2.y(), z.p3.x(), -z.p3.y());
        if (curve->closed())
            path.closeSubpath();
        bounds = bounds.united(path.controlPointRect());
        drawn.push_back({path, &c});
    }
    const double scale = dotsPerMm * unit;  // device dots per document unit: true size
    painter.save();
    painter.translate(page.center() - QPointF(0, 6 * dotsPerMm) - bounds.center() * scale);
    painter.scale(scale, scale);
    painter.setRenderHint(QPainter::Antialiasing);
    for (const Drawn& d : drawn) {
        QPen pen(d.data->style.color, d.data->style.width);
        pen.setCapStyle(Qt::RoundCap);
        pen.setJoinStyle(Qt::RoundJoin);
        painter.setPen(pen);
        painter.drawPath(d.path);
    }
    painter.restore();
    QFont font = painter.font();
    font.setPointSizeF(8);
    painter.setFont(font);
    painter.setPen(Qt::darkGray);
    const QString footer = QCoreApplication::translate("Print", "%1 — scale 1:1 (%2)")
                               .arg(fileName.isEmpty() ? QCoreApplication::translate("Print", "Untitled") : fileName,
                                    model::unitsName(project.units));
    painter.drawText(QRectF(page.left(), page.bottom() - 8 * dotsPerMm, page.width(), 8 * dotsPerMm),
                     Qt::AlignLeft | Qt::AlignBottom, footer);
}

}  // namespace curves::app
