#include "io/project_writer.h"

#include "engine/bezier_nodes.h"
#include "engine/curve_kind.h"
#include "io/project_reader.h"

#include <cstdio>
#include <string>

namespace curves::io {

namespace {

using engine::Vec3;

// A JSON string: UTF-8, with quotes, backslashes and control characters escaped. Characters
// outside the Basic Multilingual Plane (surrogate pairs in UTF-16, emoji among them) are encoded
// whole; a lone surrogate, which UTF-8 cannot carry, is written as its \u escape, so that
// load -> save -> load gives back every string exactly.
void quoted(ChunkedText& out, QStringView s)
{
    out.append('"');
    qsizetype plain = 0;  // s[plain, i) is written as it is, encoded together
    auto flush = [&](qsizetype i) {
        if (i > plain) {
            const QByteArray utf8 = s.sliced(plain, i - plain).toUtf8();
            out.append(std::string_view(utf8.constData(), std::size_t(utf8.size())));
        }
    };
    auto escape = [&](qsizetype i, std::string_view text) {
        flush(i);
        out.append(text);
        plain = i + 1;
    };
    for (qsizetype i = 0; i < s.size(); ++i) {
        const QChar c = s[i];
        const char16_t u = c.unicode();
        if (c.isHighSurrogate() && i + 1 < s.size() && s[i + 1].isLowSurrogate()) {
            ++i;
        } else if (c.isSurrogate() || (u < 0x20 && u != '\n' && u != '\t')) {
            char hex[8];
            std::snprintf(hex, sizeof hex, "\\u%04x", unsigned(u));
            escape(i, hex);
        } else if (u == '"') {
            escape(i, "\\\"");
        } else if (u == '\\') {
            escape(i, "\\\\");
        } else if (u == '\n') {
            escape(i, "\\n");
        } else if (u == '\t') {
            escape(i, "\\t");
        }
    }
    flush(s.size());
    out.append('"');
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

void vector(ChunkedText& out, const Vec3& v, int dimension)
{
    out.append('[');
    out.number(v.x());
    out.append(", ");
    out.number(v.y());
    if (dimension == 3) {
        out.append(", ");
        out.number(v.z());
    }
    out.append(']');
}

constexpr std::string_view indent = "      ";

void vectorList(ChunkedText& out, const std::vector<Vec3>& list, int dimension)
{
    if (list.empty()) {
        out.append("[]");
        return;
    }
    out.append("[\n");
    for (std::size_t i = 0; i < list.size(); ++i) {
        out.append(indent);
        out.append("  ");
        vector(out, list[i], dimension);
        out.append(i + 1 < list.size() ? ",\n" : "\n");
    }
    out.append(indent);
    out.append(']');
}

void endCondition(ChunkedText& out, const engine::EndCondition& e, engine::CurveKind kind, int dimension)
{
    const bool clamped = e.type == engine::EndCondition::Type::Clamped;
    out.append(clamped ? "{\"condition\": \"clamped\"" : "{\"condition\": \"natural\"");
    // a natural end keeps a slope the user typed, so switching back to clamped finds it again
    if (kind == engine::CurveKind::Function) {
        if (clamped || e.slope != 0.0) {
            out.append(", \"slope\": ");
            out.number(e.slope);
        }
    } else if (clamped || !e.derivative.isZero()) {
        out.append(", \"slope\": ");
        vector(out, e.derivative, dimension);
    }
    if (kind == engine::CurveKind::Hobby || e.curl != 1.0) {
        out.append(", \"curl\": ");
        out.number(e.curl);
    }
    out.append('}');
}

void curve(ChunkedText& out, const model::CurveData& c)
{
    const engine::CurveSpec& s = c.spec;
    auto key = [&](std::string_view name) {
        out.append(indent);
        out.append('"');
        out.append(name);
        out.append("\": ");
    };
    auto next = [&] { out.append(",\n"); };
    out.append("    {\n");
    key("name");
    quoted(out, c.name);
    next();
    key("kind");
    out.append('"');
    out.append(engine::kindName(s.kind));
    out.append('"');
    next();
    key("closed");
    out.append(s.closed ? "true" : "false");
    next();
    if (s.dimension == 3) {
        key("dimension");
        out.append('3');
        next();
    }
    key("parameterization");
    out.append('"');
    out.append(engine::parameterizationName(s.parameterization));
    out.append('"');
    next();
    key("tension");
    out.number(s.tension);
    next();
    key("start");
    endCondition(out, s.start, s.kind, s.dimension);
    next();
    key("end");
    endCondition(out, s.end, s.kind, s.dimension);
    next();
    key("points");
    vectorList(out, s.points, s.dimension);
    next();
    if (!s.tangents.empty()) {
        key(engine::takesGivenDirections(s.kind) ? "directions" : "tangents");
        vectorList(out, s.tangents, s.dimension);
        next();
    }
    if (!s.tensions.empty()) {
        key("tensions");
        out.append('[');
        for (std::size_t k = 0; k < s.tensions.size(); ++k) {
            if (k > 0)
                out.append(", ");
            out.number(s.tensions[k]);
        }
        out.append(']');
        next();
    }
    if (s.kind == engine::CurveKind::Bezier && !s.nodes.empty()) {
        key("nodes");
        out.append('"');
        for (engine::NodeType type : s.nodes)
            out.append(engine::nodeLetter(type));
        out.append('"');
        next();
    }
    key("style");
    out.append("{\"color\": \"");
    const QByteArray color = colorText(c.style.color);
    out.append(std::string_view(color.constData(), std::size_t(color.size())));
    out.append("\", \"width\": ");
    out.number(c.style.width);
    out.append('}');
    next();
    key("visible");
    out.append(c.visible ? "true" : "false");
    next();
    key("locked");
    out.append(c.locked ? "true\n" : "false\n");
    out.append("    }");
}

}  // namespace

QByteArray formatNumber(double v)
{
    char text[maxNumberText];
    return QByteArray(text, writeNumber(text, v) - text);
}

void writeProject(const model::Project& project, ChunkedText& out)
{
    out.append("{\n  \"format\": \"curve-designer\",\n  \"version\": ");
    out.append(std::to_string(supportedVersion));
    out.append(",\n  \"units\": ");
    quoted(out, model::unitsName(project.units));
    out.append(",\n");
    if (!project.title.isEmpty()) {
        out.append("  \"title\": ");
        quoted(out, project.title);
        out.append(",\n");
    }
    out.append("  \"curves\": [");
    for (std::size_t i = 0; i < project.curves.size(); ++i) {
        out.append(i == 0 ? "\n" : ",\n");
        curve(out, project.curves[i]);
    }
    out.append(project.curves.empty() ? "]\n}\n" : "\n  ]\n}\n");
    out.flush();
}

QByteArray writeProject(const model::Project& project)
{
    return collectText([&project](ChunkedText& out) { writeProject(project, out); });
}

}  // namespace curves::io
