#include "io/project_writer.h"

#include "engine/bezier_nodes.h"
#include "engine/curve_kind.h"
#include "io/project_reader.h"

#include <QLocale>

namespace curves::io {

namespace {

using engine::Vec3;

// A JSON string: UTF-8, with quotes, backslashes and control characters escaped. Characters
// outside the Basic Multilingual Plane (surrogate pairs in UTF-16, emoji among them) are encoded
// whole; a lone surrogate, which UTF-8 cannot carry, is written as its \u escape, so that
// load -> save -> load gives back every string exactly.
QByteArray quoted(const QString& s)
{
    QByteArray out = "\"";
    QString plain;  // characters written as they are, encoded together
    auto flush = [&] {
        out += plain.toUtf8();
        plain.clear();
    };
    auto escape = [&](char16_t u) {
        flush();
        out += "\\u" + QByteArray::number(u, 16).rightJustified(4, '0');
    };
    for (qsizetype i = 0; i < s.size(); ++i) {
        const QChar c = s[i];
        const char16_t u = c.unicode();
        if (c.isHighSurrogate() && i + 1 < s.size() && s[i + 1].isLowSurrogate()) {
            plain += c;
            plain += s[++i];
        } else if (c.isSurrogate()) {
            escape(u);
        } else if (u == '"' || u == '\\') {
            flush();
            out += '\\';
            out += char(u);
        } else if (u == '\n') {
            flush();
            out += "\\n";
        } else if (u == '\t') {
            flush();
            out += "\\t";
        } else if (u < 0x20) {
            escape(u);
        } else {
            plain += c;
        }
    }
    flush();
    return out + '"';
}

// "#1f77b4", or "#123456789abc" for a colour read with more than 8 bits a channel (QColor keeps
// 16): written as precisely as it was read, so a save never changes a colour.
QByteArray colorText(const QColor& color)
{
    const QRgba64 v = color.rgba64();
    const bool eightBits = v.red() == v.red8() * 257 && v.green() == v.green8() * 257 && v.blue() == v.blue8() * 257;
    if (eightBits)
        return color.name(QColor::HexRgb).toLatin1();
    auto hex4 = [](quint16 c) { return QByteArray::number(c, 16).rightJustified(4, '0'); };
    return '#' + hex4(v.red()) + hex4(v.green()) + hex4(v.blue());
}

QByteArray vector(const Vec3& v, int dimension)
{
    QByteArray out = "[" + formatNumber(v.x()) + ", " + formatNumber(v.y());
    if (dimension == 3)
        out += ", " + formatNumber(v.z());
    return out + "]";
}

QByteArray vectorList(const std::vector<Vec3>& list, int dimension, const QByteArray& indent)
{
    if (list.empty())
        return "[]";
    QByteArray out = "[\n";
    for (std::size_t i = 0; i < list.size(); ++i)
        out += indent + "  " + vector(list[i], dimension) + (i + 1 < list.size() ? ",\n" : "\n");
    return out + indent + "]";
}

QByteArray endCondition(const engine::EndCondition& e, engine::CurveKind kind, int dimension)
{
    const bool clamped = e.type == engine::EndCondition::Type::Clamped;
    QByteArray out = QByteArray("{\"condition\": \"") + (clamped ? "clamped" : "natural") + "\"";
    // a natural end keeps a slope the user typed, so switching back to clamped finds it again
    if (kind == engine::CurveKind::Function) {
        if (clamped || e.slope != 0.0)
            out += ", \"slope\": " + formatNumber(e.slope);
    } else if (clamped || !e.derivative.isZero()) {
        out += ", \"slope\": " + vector(e.derivative, dimension);
    }
    return out + "}";
}

QByteArray curve(const model::CurveData& c)
{
    const engine::CurveSpec& s = c.spec;
    const QByteArray in = "      ";
    auto line = [&](const char* key, const QByteArray& value) { return in + "\"" + key + "\": " + value + ",\n"; };
    QByteArray out = "    {\n";
    out += line("name", quoted(c.name));
    out += line("kind", quoted(QString::fromLatin1(engine::kindName(s.kind).data())));
    out += line("closed", s.closed ? "true" : "false");
    if (s.dimension == 3)
        out += line("dimension", "3");
    out += line("parameterization", quoted(QString::fromLatin1(engine::parameterizationName(s.parameterization).data())));
    out += line("tension", formatNumber(s.tension));
    out += line("start", endCondition(s.start, s.kind, s.dimension));
    out += line("end", endCondition(s.end, s.kind, s.dimension));
    out += line("points", vectorList(s.points, s.dimension, in));
    if (!s.tangents.empty())
        out += line("tangents", vectorList(s.tangents, s.dimension, in));
    if (s.kind == engine::CurveKind::Bezier && !s.nodes.empty()) {
        QByteArray letters;
        for (engine::NodeType type : s.nodes)
            letters += engine::nodeLetter(type);
        out += line("nodes", '"' + letters + '"');
    }
    out += line("style", "{\"color\": " + ('"' + colorText(c.style.color) + '"') + ", \"width\": " +
                             formatNumber(c.style.width) + "}");
    out += line("visible", c.visible ? "true" : "false");
    out += in + "\"locked\": " + (c.locked ? "true" : "false") + "\n";
    return out + "    }";
}

}  // namespace

QByteArray formatNumber(double v)
{
    return QByteArray::number(model::canonical(v), 'g', QLocale::FloatingPointShortest);
}

QByteArray writeProject(const model::Project& project)
{
    QByteArray out = "{\n";
    out += "  \"format\": \"curve-designer\",\n";
    out += "  \"version\": " + QByteArray::number(supportedVersion) + ",\n";
    out += "  \"units\": " + quoted(model::unitsName(project.units)) + ",\n";
    if (!project.title.isEmpty())
        out += "  \"title\": " + quoted(project.title) + ",\n";
    out += "  \"curves\": [";
    for (std::size_t i = 0; i < project.curves.size(); ++i)
        out += (i == 0 ? "\n" : ",\n") + curve(project.curves[i]);
    out += project.curves.empty() ? "]\n" : "\n  ]\n";
    return out + "}\n";
}

}  // namespace curves::io
