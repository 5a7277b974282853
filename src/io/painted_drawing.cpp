#include "io/painted_drawing.h"

#include "io/output_coordinates.h"

#include <QBuffer>
#include <QCoreApplication>
#include <QImage>
#include <QImageWriter>
#include <QPainter>
#include <QPainterPath>

#include <cmath>

namespace curves::io {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("PaintedDrawing", text);
}

QPainterPath pathOf(const DrawnCurve& c, const Placement& p, double minX, double maxY)
{
    auto at = [&](const engine::Vec3& v) { return onPage(v, minX, maxY, p.origin, p.scale); };
    QPainterPath path;
    path.moveTo(at(c.start()));
    c.forEachPiece([&](const engine::CubicBezier& z) { path.cubicTo(at(z.c1), at(z.c2), at(z.p3)); });
    if (c.closed)
        path.closeSubpath();
    return path;
}

}  // namespace

void paintDrawing(QPainter& painter, const Drawing& d, const Placement& p, double minStroke)
{
    painter.save();
    painter.setRenderHint(QPainter::Antialiasing);
    painter.setBrush(Qt::NoBrush);
    for (const DrawnCurve& c : d.curves) {
        QPen pen(c.color, std::max(c.width * p.scale, minStroke));
        pen.setCapStyle(Qt::RoundCap);
        pen.setJoinStyle(Qt::RoundJoin);
        painter.setPen(pen);
        painter.drawPath(pathOf(c, p, d.minX, d.maxY));
    }
    // the control points layer: polygon and markers, in grey, above the curves
    const double diagonal = std::hypot(d.width(), d.height()) * p.scale;
    const double marker = std::max(diagonal * 0.004, minStroke * 1.5);
    for (const DrawnCurve& c : d.curves) {
        if (c.controlPoints.empty())
            continue;
        QPen pen(QColor(110, 110, 110), std::max(diagonal * 0.0008, minStroke * 0.5), Qt::DashLine);
        painter.setPen(pen);
        QPolygonF polygon;
        for (const engine::Vec3& v : c.controlPoints)
            polygon << onPage(v, d.minX, d.maxY, p.origin, p.scale);
        painter.drawPolyline(polygon);
        pen.setStyle(Qt::SolidLine);
        painter.setPen(pen);
        painter.setBrush(Qt::white);
        for (const QPointF& q : polygon)
            painter.drawEllipse(q, marker, marker);
        painter.setBrush(Qt::NoBrush);
    }
    painter.restore();
}

Placement placeOnPage(const Drawing& d, const QRectF& area, double dotsPerMm, bool fitToPage)
{
    const double w = std::max(d.width(), 1e-12), h = std::max(d.height(), 1e-12);
    const double scale = fitToPage ? std::min(area.width() / w, area.height() / h)
                                   : dotsPerMm * model::millimetresPerUnit(d.units);
    return {scale, area.center() - QPointF(w, h) * (scale / 2.0)};
}

std::variant<QByteArray, Error> pngImage(const Drawing& d, const ExportOptions& o, const QString& target)
{
    const double unit = model::millimetresPerUnit(d.units);
    const double w = std::max(d.width(), 1e-9), h = std::max(d.height(), 1e-9);
    double scale = o.dpi / 25.4 * unit;  // pixels per document unit
    if (o.pixelWidth > 0)
        scale = o.pixelWidth / w;
    const double pw = std::ceil(w * scale), ph = std::ceil(h * scale);
    if (!(scale > 0) || pw * ph > double(maxRasterPixels) || pw > 100000 || ph > 100000)
        return Error{target, QString(), tr("would be %1 × %2 pixels, more than an image may hold; lower the resolution")
                                            .arg(pw, 0, 'f', 0).arg(ph, 0, 'f', 0)};
    QImage image(int(std::max(pw, 1.0)), int(std::max(ph, 1.0)), QImage::Format_ARGB32_Premultiplied);
    if (image.isNull())
        return Error{target, QString(), tr("there is not enough memory for a %1 × %2 image").arg(pw).arg(ph)};
    image.fill(o.transparent ? Qt::transparent : Qt::white);
    const double dpi = scale * 25.4 / unit;
    image.setDotsPerMeterX(int(std::lround(dpi / 0.0254)));
    image.setDotsPerMeterY(int(std::lround(dpi / 0.0254)));
    QPainter painter(&image);
    paintDrawing(painter, d, {scale, QPointF(0, 0)}, 1.0);
    painter.end();
    QByteArray bytes;
    QBuffer buffer(&bytes);
    buffer.open(QIODevice::WriteOnly);
    QImageWriter writer(&buffer, "png");
    if (!writer.write(image))
        return Error{target, QString(), tr("the PNG could not be encoded: %1").arg(writer.errorString())};
    return bytes;
}

}  // namespace curves::io
