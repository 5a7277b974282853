#include "io/svg_writer.h"

#include "io/output_coordinates.h"
#include "io/project_writer.h"

#include <cmath>

namespace curves::io {

namespace {

using engine::Vec3;

QByteArray escaped(const QString& s)
{
    return s.toHtmlEscaped().toUtf8();
}

QByteArray xy(const Vec3& p)
{
    return formatNumber(p.x()) + ' ' + formatNumber(svgY(p.y()));
}

// "curve-3-leaf" from a name: an XML id that stays unique by its index.
QByteArray elementId(std::size_t index, const QString& name)
{
    QByteArray id = "curve-" + QByteArray::number(qulonglong(index + 1));
    QByteArray slug;
    for (const QChar c : name)
        slug += c.isLetterOrNumber() && c.unicode() < 128 ? char(c.toLower().unicode()) : '-';
    while (slug.contains("--"))
        slug.replace("--", "-");
    if (slug.startsWith('-'))
        slug.remove(0, 1);
    if (slug.endsWith('-'))
        slug.chop(1);
    return slug.isEmpty() ? id : id + '-' + slug;
}

QByteArray pathData(const DrawnCurve& c)
{
    QByteArray d = "M " + xy(c.pieces.front().p0);
    for (const engine::CubicBezier& z : c.pieces)
        d += " C " + xy(z.c1) + ' ' + xy(z.c2) + ' ' + xy(z.p3);
    if (c.closed)
        d += " Z";
    return d;
}

}  // namespace

QByteArray svgDocument(const Drawing& d)
{
    const double w = std::max(d.width(), 1e-9), h = std::max(d.height(), 1e-9);
    const QByteArray unit = d.units == model::Units::Pixels ? QByteArray() : model::unitsName(d.units).toLatin1();
    QByteArray out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + formatNumber(w) + unit +
           "\" height=\"" + formatNumber(h) + unit + "\" viewBox=\"" + formatNumber(d.minX) + ' ' +
           formatNumber(svgY(d.maxY)) + ' ' + formatNumber(w) + ' ' + formatNumber(h) + "\">\n";
    out += "  <title>" + escaped(d.title.isEmpty() ? QStringLiteral("Curve Designer drawing") : d.title) + "</title>\n";
    if (d.view != engine::StandardView::Top)  // say which side the drawing is seen from
        out += "  <desc>" + escaped(QStringLiteral("%1 view").arg(viewDisplayName(d.view))) + "</desc>\n";
    for (std::size_t i = 0; i < d.curves.size(); ++i) {
        const DrawnCurve& c = d.curves[i];
        out += "  <path id=\"" + elementId(i, c.name) + "\" fill=\"none\" stroke=\"" + c.color.name(QColor::HexRgb).toLatin1() +
               "\" stroke-width=\"" + formatNumber(c.width) +
               "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"\n        d=\"" + pathData(c) + "\">\n";
        out += "    <title>" + escaped(c.name) + "</title>\n  </path>\n";
    }
    bool anyControls = false;
    for (const DrawnCurve& c : d.curves)
        anyControls = anyControls || !c.controlPoints.empty();
    if (anyControls) {
        const double diagonal = std::hypot(w, h);
        const QByteArray stroke = formatNumber(diagonal * 0.0008), radius = formatNumber(diagonal * 0.004);
        out += "  <g id=\"control-points\" fill=\"none\" stroke=\"#6e6e6e\" stroke-width=\"" + stroke + "\">\n";
        for (std::size_t i = 0; i < d.curves.size(); ++i) {
            const DrawnCurve& c = d.curves[i];
            if (c.controlPoints.empty())
                continue;
            QByteArray points;
            for (const Vec3& p : c.controlPoints)
                points += (points.isEmpty() ? "" : " ") + formatNumber(p.x()) + ',' + formatNumber(svgY(p.y()));
            out += "    <polyline id=\"" + elementId(i, c.name) + "-polygon\" stroke-dasharray=\"" + formatNumber(diagonal * 0.004) +
                   "\" points=\"" + points + "\"/>\n";
            for (const Vec3& p : c.controlPoints)
                out += "    <circle cx=\"" + formatNumber(p.x()) + "\" cy=\"" + formatNumber(svgY(p.y())) + "\" r=\"" + radius +
                       "\" fill=\"#ffffff\"/>\n";
        }
        out += "  </g>\n";
    }
    return out + "</svg>\n";
}

}  // namespace curves::io
