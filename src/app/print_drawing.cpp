#include "app/print_drawing.h"

#include "io/painted_drawing.h"

#include <QCoreApplication>
#include <QPainter>
#include <QPrinter>

namespace curves::app {

void printDrawing(QPrinter& printer, const model::Project& project, const QString& fileName, bool fitToPage)
{
    QPainter painter(&printer);
    if (!painter.isActive())
        return;
    const double dotsPerMm = printer.resolution() / 25.4;
    const QRectF page = printer.pageLayout().paintRectPixels(printer.resolution());
    const double footer = 8 * dotsPerMm;
    const QRectF area(0, 0, page.width(), page.height() - footer);  // the painter starts at the margins
    const io::Drawing drawing = io::collectDrawing(project, io::ExportOptions{});
    const io::Placement placement = io::placeOnPage(drawing, area, dotsPerMm, fitToPage);
    io::paintDrawing(painter, drawing, placement);
    const double mmPerUnit = model::millimetresPerUnit(project.units);
    const double ratio = placement.scale / (dotsPerMm * mmPerUnit);  // paper mm per document mm
    const QString scale = std::abs(ratio - 1.0) < 1e-9 ? QStringLiteral("1:1")
                          : ratio < 1.0 ? QStringLiteral("1:%1").arg(1.0 / ratio, 0, 'g', 4)
                                        : QStringLiteral("%1:1").arg(ratio, 0, 'g', 4);
    QFont font = painter.font();
    font.setPointSizeF(8);
    painter.setFont(font);
    painter.setPen(Qt::darkGray);
    const QString name = fileName.isEmpty() ? QCoreApplication::translate("Print", "Untitled") : fileName;
    painter.drawText(QRectF(0, page.height() - footer, page.width(), footer), Qt::AlignLeft | Qt::AlignBottom,
                     QCoreApplication::translate("Print", "%1 — scale %2 (%3)").arg(name, scale, model::unitsName(project.units)));
}

}  // namespace curves::app
