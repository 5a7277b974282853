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

void append(ChunkedText& out, const QByteArray& text)
{
    out.append(std::string_view(text.constData(), std::size_t(text.size())));
}

void xy(ChunkedText& out, const Vec3& p)
{
    out.number(p.x());
    out.append(' ');
    out.number(svgY(p.y()));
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

void pathData(ChunkedText& out, const DrawnCurve& c)
{
    out.append("M ");
    xy(out, c.start());
    c.forEachPiece([&](const engine::CubicBezier& z) {
        out.append(" C ");
        xy(out, z.c1);
        out.append(' ');
        xy(out, z.c2);
        out.append(' ');
        xy(out, z.p3);
    });
    if (c.closed)
        out.append(" Z");
}

}  // namespace

QByteArray svgDocument(const Drawing& drawing)
{
    return collectText([&drawing](ChunkedText& out) { writeSvg(drawing, out); });
}

void writeSvg(const Drawing& d, ChunkedText& out)
{
    const double w = std::max(d.width(), 1e-9), h = std::max(d.height(), 1e-9);
    const QByteArray unit = d.units == model::Units::Pixels ? QByteArray() : model::unitsName(d.units).toLatin1();
    append(out, "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
    append(out, "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + formatNumber(w) + unit +
                    "\" height=\"" + formatNumber(h) + unit + "\" viewBox=\"" + formatNumber(d.minX) + ' ' +
                    formatNumber(svgY(d.maxY)) + ' ' + formatNumber(w) + ' ' + formatNumber(h) + "\">\n");
    append(out, "  <title>" + escaped(d.title.isEmpty() ? QStringLiteral("Curve Designer drawing") : d.title) + "</title>\n");
    if (d.view != engine::StandardView::Top)  // say which side the drawing is seen from
        append(out, "  <desc>" + escaped(QStringLiteral("%1 view").arg(viewDisplayName(d.view))) + "</desc>\n");
    for (std::size_t i = 0; i < d.curves.size(); ++i) {
        const DrawnCurve& c = d.curves[i];
        append(out, "  <path id=\"" + elementId(i, c.name) + "\" fill=\"none\" stroke=\"" + c.color.name(QColor::HexRgb).toLatin1() +
                        "\" stroke-width=\"" + formatNumber(c.width) + "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"\n        d=\"");
        pathData(out, c);
        append(out, "\">\n    <title>" + escaped(c.name) + "</title>\n  </path>\n");
    }
    bool anyControls = false;
    for (const DrawnCurve& c : d.curves)
        anyControls = anyControls || !c.controlPoints.empty();
    if (anyControls) {
        const double diagonal = std::hypot(w, h);
        const QByteArray stroke = formatNumber(diagonal * 0.0008), radius = formatNumber(diagonal * 0.004);
        append(out, "  <g id=\"control-points\" fill=\"none\" stroke=\"#6e6e6e\" stroke-width=\"" + stroke + "\">\n");
        for (std::size_t i = 0; i < d.curves.size(); ++i) {
            const DrawnCurve& c = d.curves[i];
            if (c.controlPoints.empty())
                continue;
            append(out, "    <polyline id=\"" + elementId(i, c.name) + "-polygon\" stroke-dasharray=\"" + formatNumber(diagonal * 0.004) +
                            "\" points=\"");
            for (std::size_t k = 0; k < c.controlPoints.size(); ++k) {
                if (k > 0)
                    out.append(' ');
                out.number(c.controlPoints[k].x());
                out.append(',');
                out.number(svgY(c.controlPoints[k].y()));
            }
            out.append("\"/>\n");
            for (const Vec3& p : c.controlPoints) {
                out.append("    <circle cx=\"");
                out.number(p.x());
                out.append("\" cy=\"");
                out.number(svgY(p.y()));
                append(out, "\" r=\"" + radius + "\" fill=\"#ffffff\"/>\n");
            }
        }
        out.append("  </g>\n");
    }
    out.append("</svg>\n");
    out.flush();
}

}  // namespace curves::io
