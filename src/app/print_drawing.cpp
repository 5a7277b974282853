#include "app/print_drawing.h"

#include "io/painted_drawing.h"

#include <QCoreApplication>
#include <QPainter>
#include <QPrinter>

#include <cmath>

namespace curves::app {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("Print", text);
}

QString scaleText(double ratio)
{
    if (std::abs(ratio - 1.0) < 1e-9)
        return QStringLiteral("1:1");
    return ratio < 1.0 ? QStringLiteral("1:%1").arg(1.0 / ratio, 0, 'g', 4) : QStringLiteral("%1:1").arg(ratio, 0, 'g', 4);
}

}  // namespace

double paintCalibrationRuler(QPainter& painter, double x, double y, double dotsPerMm, model::Units units)
{
    const bool inches = units == model::Units::Inches;
    // ticks: every mm (every 1/16 in), longer every 5 mm (1/4 in), labelled every 10 mm (1 in)
    const int ticks = inches ? 4 * 16 : 100;
    const double tick = inches ? 25.4 / 16.0 * dotsPerMm : dotsPerMm;
    const double length = ticks * tick;
    painter.save();
    QPen pen(Qt::black, 0.15 * dotsPerMm);
    pen.setCapStyle(Qt::FlatCap);
    painter.setPen(pen);
    painter.drawLine(QPointF(x, y), QPointF(x + length, y));
    QFont font = painter.font();
    font.setPointSizeF(6);
    painter.setFont(font);
    for (int k = 0; k <= ticks; ++k) {
        const bool labelled = inches ? k % 16 == 0 : k % 10 == 0;
        const bool medium = inches ? k % 4 == 0 : k % 5 == 0;
        const double h = (labelled ? 3.0 : medium ? 2.0 : 1.2) * dotsPerMm;
        const double at = x + k * tick;
        painter.drawLine(QPointF(at, y), QPointF(at, y - h));
        if (labelled)
            painter.drawText(QPointF(at + 0.4 * dotsPerMm, y - 2.0 * dotsPerMm), QString::number(inches ? k / 16 : k / 10 * 10));
    }
    painter.drawText(QPointF(x + length + 1.5 * dotsPerMm, y), inches ? tr("4 in: measure it to check the printer's scale")
                                                                      : tr("100 mm: measure it to check the printer's scale"));
    painter.restore();
    return length;
}

void printDrawing(QPrinter& printer, const model::Project& project, const QString& fileName, const PrintOptions& options)
{
    QPainter painter(&printer);
    if (!painter.isActive())
        return;
    const double dotsPerMm = printer.resolution() / 25.4;
    const QRectF page = printer.pageLayout().paintRectPixels(printer.resolution());
    const double footer = (options.ruler ? 16 : 8) * dotsPerMm;
    const QRectF area(0, 0, page.width(), page.height() - footer);  // the painter starts at the margins
    io::ExportOptions chosen;
    chosen.view = options.view;
    const io::Drawing drawing = io::collectDrawing(project, chosen);
    const io::Placement placement = io::placeOnPage(drawing, area, dotsPerMm, options.fitToPage);
    io::paintDrawing(painter, drawing, placement);
    const double ratio = placement.scale / (dotsPerMm * model::millimetresPerUnit(project.units));  // paper per document mm
    QFont font = painter.font();
    font.setPointSizeF(8);
    painter.setFont(font);
    painter.setPen(Qt::darkGray);
    QString name = fileName.isEmpty() ? tr("Untitled") : fileName;
    if (options.view != engine::StandardView::Top)
        name = tr("%1 — %2 view").arg(name, io::viewDisplayName(options.view));
    painter.drawText(QRectF(0, page.height() - footer, page.width(), footer), Qt::AlignLeft | Qt::AlignBottom,
                     tr("%1 — scale %2 (%3)").arg(name, scaleText(ratio), model::unitsName(project.units)));
    if (options.ruler)
        paintCalibrationRuler(painter, 0.0, page.height() - 7 * dotsPerMm, dotsPerMm, project.units);
}

}  // namespace curves::app
