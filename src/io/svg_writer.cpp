#include "io/svg_writer.h"

#include "engine/analysis.h"
#include "io/project_writer.h"

#include <algorithm>

namespace curves::io {

namespace {

using engine::Vec3;

QByteArray escaped(const QString& s)
{
    return s.toHtmlEscaped().toUtf8();
}

QByteArray xy(const Vec3& p)
{
    return formatNumber(p.x()) + ' ' + formatNumber(-p.y());  // SVG's y points down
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
    slug = slug.trimmed();
    if (slug.startsWith('-'))
        slug.remove(0, 1);
    if (slug.endsWith('-'))
        slug.chop(1);
    return slug.isEmpty() ? id : id + '-' + slug;
}

QByteArray pathData(const engine::PiecewiseCurve& curve)
{
    const auto& pieces = curve.bezier();
    QByteArray d = "M " + xy(pieces.front().p0);
    for (const engine::CubicBezier& z : pieces)
        d += " C " + xy(z.c1) + ' ' + xy(z.c2) + ' ' + xy(z.p3);
    if (curve.closed())
        d += " Z";
    return d;
}

}  // namespace

QByteArray svgDocument(const model::Project& project, const SvgOptions& options)
{
    struct Drawn {
        std::size_t index;
        const model::CurveData* data;
        engine::PiecewiseCurve curve;
    };
    std::vector<Drawn> drawn;
    Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
    double widest = 0.0;
    for (std::size_t i = 0; i < project.curves.size(); ++i) {
        const model::CurveData& c = project.curves[i];
        if (options.visibleOnly && !c.visible)
            continue;
        engine::BuildResult r = engine::PiecewiseCurve::build(c.spec);
        auto* curve = std::get_if<engine::PiecewiseCurve>(&r);
        if (!curve || curve->segmentCount() == 0)
            continue;
        const engine::Box box = engine::boundingBox(*curve);
        lo = lo.cwiseMin(box.min);
        hi = hi.cwiseMax(box.max);
        widest = std::max(widest, c.style.width);
        drawn.push_back({i, &c, std::move(*curve)});
    }
    if (drawn.empty())
        lo = hi = Vec3::Zero();
    const double pad = options.margin + widest / 2.0;
    const double x0 = lo.x() - pad, y0 = -hi.y() - pad;
    const double w = std::max(hi.x() - lo.x() + 2 * pad, 1e-9), h = std::max(hi.y() - lo.y() + 2 * pad, 1e-9);
    const QByteArray unit = project.units == model::Units::Pixels ? QByteArray() : model::unitsName(project.units).toLatin1();
    QByteArray out = "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n";
    out += "<svg xmlns=\"http://www.w3.org/2000/svg\" version=\"1.1\" width=\"" + formatNumber(w) + unit +
           "\" height=\"" + formatNumber(h) + unit + "\" viewBox=\"" + formatNumber(x0) + ' ' + formatNumber(y0) + ' ' +
           formatNumber(w) + ' ' + formatNumber(h) + "\">\n";
    out += "  <title>" + escaped(project.title.isEmpty() ? QStringLiteral("Curve Designer drawing") : project.title) + "</title>\n";
    for (const Drawn& d : drawn) {
        out += "  <path id=\"" + elementId(d.index, d.data->name) + "\" fill=\"none\" stroke=\"" +
               d.data->style.color.name(QColor::HexRgb).toLatin1() + "\" stroke-width=\"" + formatNumber(d.data->style.width) +
               "\" stroke-linecap=\"round\" stroke-linejoin=\"round\"\n        d=\"" + pathData(d.curve) + "\">\n";
        out += "    <title>" + escaped(d.data->name) + "</title>\n  </path>\n";
    }
    return out + "</svg>\n";
}

}  // namespace curves::io
