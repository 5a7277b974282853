#include "io/svg_shapes.h"

#include "io/svg_values.h"

#include <QCoreApplication>

#include <cmath>

namespace curves::io::svg {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("SvgShapes", text);
}

struct Invalid {
    QString message;
};

// A coordinate or length attribute in user units (px; mm and the other absolute units converted).
double length(const QXmlStreamAttributes& attributes, const char* name, double fallback = 0.0)
{
    const QLatin1StringView key(name);
    if (!attributes.hasAttribute(key))
        return fallback;
    const QString text = attributes.value(key).toString();
    const auto l = parseLength(text);
    if (!l)
        throw Invalid{tr("%1: expected a length, got \"%2\"").arg(key, text)};
    const auto scale = pixelsPerUnit(l->unit);
    if (!scale)
        throw Invalid{tr("%1: the unit \"%2\" is not supported (use a number, px, mm, cm, in, pt or pc)").arg(key, l->unit)};
    return l->value * *scale;
}

QString n(double v)
{
    return QString::number(v, 'g', 17);  // exact: the path reader gets the very doubles
}

QString arc(double rx, double ry, double x, double y)
{
    return QStringLiteral(" A %1 %2 0 0 1 %3 %4").arg(n(rx), n(ry), n(x), n(y));
}

// SVG 2: from (cx + rx, cy) a quarter at a time in the direction of positive angles.
QString ellipseData(double cx, double cy, double rx, double ry)
{
    return QStringLiteral("M %1 %2").arg(n(cx + rx), n(cy)) + arc(rx, ry, cx, cy + ry) + arc(rx, ry, cx - rx, cy) +
           arc(rx, ry, cx, cy - ry) + arc(rx, ry, cx + rx, cy) + QStringLiteral(" Z");
}

// SVG 2's rounded rectangle: rx and ry stand in for each other and are at most half the sides.
QString rectData(const QXmlStreamAttributes& a)
{
    const double x = length(a, "x"), y = length(a, "y"), w = length(a, "width"), h = length(a, "height");
    if (w < 0 || h < 0)
        throw Invalid{tr("a rect's width and height must not be negative")};
    if (w == 0 || h == 0)
        return {};  // draws nothing
    const auto given = [&](const char* name) {
        const QLatin1StringView key(name);
        return a.hasAttribute(key) && a.value(key).trimmed() != QLatin1String("auto");
    };
    double rx = given("rx") ? length(a, "rx") : -1.0, ry = given("ry") ? length(a, "ry") : -1.0;
    if (rx < 0 && given("rx"))
        throw Invalid{tr("rx must not be negative")};
    if (ry < 0 && given("ry"))
        throw Invalid{tr("ry must not be negative")};
    if (rx < 0)
        rx = std::max(ry, 0.0);
    if (ry < 0)
        ry = rx;
    rx = std::min(rx, w / 2.0);
    ry = std::min(ry, h / 2.0);
    if (rx == 0.0 || ry == 0.0)
        return QStringLiteral("M %1 %2 H %3 V %4 H %1 Z").arg(n(x), n(y), n(x + w), n(y + h));
    QString d = QStringLiteral("M %1 %2").arg(n(x + rx), n(y));
    if (x + rx < x + w - rx)
        d += QStringLiteral(" H %1").arg(n(x + w - rx));
    d += arc(rx, ry, x + w, y + ry);
    if (y + ry < y + h - ry)
        d += QStringLiteral(" V %1").arg(n(y + h - ry));
    d += arc(rx, ry, x + w - rx, y + h);
    if (x + rx < x + w - rx)
        d += QStringLiteral(" H %1").arg(n(x + rx));
    d += arc(rx, ry, x, y + h - ry);
    if (y + ry < y + h - ry)
        d += QStringLiteral(" V %1").arg(n(y + ry));
    return d + arc(rx, ry, x + rx, y) + QStringLiteral(" Z");
}

QString pointsData(const QXmlStreamAttributes& a, bool closed, QString& error)
{
    const QString text = a.value(QLatin1String("points")).toString();
    auto parsed = parseNumberList(text);
    std::vector<double> v;
    if (auto* e = std::get_if<PathDataError>(&parsed))
        error = tr("points at offset %1: %2").arg(e->offset).arg(e->message);  // drawn up to the error, as SVG says
    else
        v = std::get<std::vector<double>>(std::move(parsed));
    if (v.size() % 2 != 0) {
        if (error.isEmpty())
            error = tr("points: an odd count of numbers (%1); the last is left out").arg(v.size());
        v.pop_back();
    }
    if (v.size() < 4)
        return {};
    QString d = QStringLiteral("M %1 %2").arg(n(v[0]), n(v[1]));
    for (std::size_t i = 2; i + 1 < v.size(); i += 2)
        d += QStringLiteral(" L %1 %2").arg(n(v[i]), n(v[i + 1]));
    return closed ? d + QStringLiteral(" Z") : d;
}

}  // namespace

bool isShape(const QString& e)
{
    return e == QLatin1String("path") || e == QLatin1String("line") || e == QLatin1String("polyline") ||
           e == QLatin1String("polygon") || e == QLatin1String("rect") || e == QLatin1String("circle") ||
           e == QLatin1String("ellipse");
}

ShapeGeometry shapeGeometry(const QString& e, const QXmlStreamAttributes& a, double arcTolerance)
{
    ShapeGeometry out;
    QString d;
    bool fromPath = false;
    try {
        if (e == QLatin1String("path")) {
            d = a.value(QLatin1String("d")).toString();
            fromPath = true;
        } else if (e == QLatin1String("line")) {
            d = QStringLiteral("M %1 %2 L %3 %4").arg(n(length(a, "x1")), n(length(a, "y1")), n(length(a, "x2")), n(length(a, "y2")));
        } else if (e == QLatin1String("polyline") || e == QLatin1String("polygon")) {
            d = pointsData(a, e == QLatin1String("polygon"), out.error);
        } else if (e == QLatin1String("rect")) {
            d = rectData(a);
        } else if (e == QLatin1String("circle")) {
            const double r = length(a, "r");
            if (r < 0)
                throw Invalid{tr("a circle's r must not be negative")};
            if (r > 0)
                d = ellipseData(length(a, "cx"), length(a, "cy"), r, r);
        } else if (e == QLatin1String("ellipse")) {
            const double cx = length(a, "cx"), cy = length(a, "cy");
            const bool rxAuto = !a.hasAttribute(QLatin1String("rx")) || a.value(QLatin1String("rx")) == QLatin1String("auto");
            const bool ryAuto = !a.hasAttribute(QLatin1String("ry")) || a.value(QLatin1String("ry")) == QLatin1String("auto");
            double rx = rxAuto ? 0.0 : length(a, "rx"), ry = ryAuto ? 0.0 : length(a, "ry");
            if (rxAuto)
                rx = ry;
            if (ryAuto)
                ry = rx;
            if (rx < 0 || ry < 0)
                throw Invalid{tr("an ellipse's rx and ry must not be negative")};
            if (rx > 0 && ry > 0)
                d = ellipseData(cx, cy, rx, ry);
        }
    } catch (const Invalid& invalid) {
        out.error = invalid.message;
        return out;
    }
    if (d.trimmed().isEmpty())
        return out;
    auto parsed = parsePathData(d, arcTolerance);
    if (auto* error = std::get_if<PathDataError>(&parsed)) {
        // Only a path's own data can be wrong: the shapes' is made above from checked numbers.
        out.error = fromPath ? tr("d at offset %1: %2").arg(error->offset).arg(error->message) : error->message;
        out.subpaths = std::move(error->drawn);
    } else {
        out.subpaths = std::get<std::vector<PathSubpath>>(std::move(parsed));
    }
    return out;
}

}  // namespace curves::io::svg
