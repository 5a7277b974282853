#include "io/svg_values.h"

#include "io/svg_path.h"

#include <QRegularExpression>

#include <cmath>
#include <numbers>

namespace curves::io::svg {

namespace {

std::optional<std::vector<double>> numbers(const QString& text)
{
    auto r = parseNumberList(text);
    if (auto* list = std::get_if<std::vector<double>>(&r))
        return std::move(*list);
    return std::nullopt;
}

// cos and sin of an angle in degrees, exact at multiples of 90°.
std::pair<double, double> cosSin(double degrees)
{
    const double turns = degrees / 90.0;
    if (turns == std::floor(turns) && std::abs(turns) < 1e15) {
        switch (((long long)turns % 4 + 4) % 4) {
        case 0: return {1.0, 0.0};
        case 1: return {0.0, 1.0};
        case 2: return {-1.0, 0.0};
        default: return {0.0, -1.0};
        }
    }
    const double radians = degrees * std::numbers::pi / 180.0;
    return {std::cos(radians), std::sin(radians)};
}

std::optional<Affine> transformFunction(const QString& name, const std::vector<double>& v)
{
    const std::size_t n = v.size();
    if (name == QLatin1String("matrix") && n == 6)
        return Affine{v[0], v[1], v[2], v[3], v[4], v[5]};
    if (name == QLatin1String("translate") && (n == 1 || n == 2))
        return translation(v[0], n == 2 ? v[1] : 0.0);
    if (name == QLatin1String("scale") && (n == 1 || n == 2))
        return scaling(v[0], n == 2 ? v[1] : v[0]);
    if (name == QLatin1String("rotate") && (n == 1 || n == 3)) {
        const auto [c, s] = cosSin(v[0]);
        const Affine r{c, s, -s, c, 0.0, 0.0};
        return n == 1 ? r : translation(v[1], v[2]) * r * translation(-v[1], -v[2]);
    }
    if ((name == QLatin1String("skewx") || name == QLatin1String("skewy")) && n == 1) {
        const auto [c, s] = cosSin(v[0]);
        if (c == 0.0)
            return std::nullopt;  // tan 90° is no number
        return name == QLatin1String("skewx") ? Affine{1, 0, s / c, 1, 0, 0} : Affine{1, s / c, 0, 1, 0, 0};
    }
    return std::nullopt;
}

std::optional<double> colorChannel(const QString& text, double percentScale)
{
    QString t = text.trimmed();
    const bool percent = t.endsWith(QLatin1Char('%'));
    if (percent)
        t.chop(1);
    bool ok = false;
    const double v = t.toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return percent ? v / 100.0 * percentScale : v;
}

// rgb(), rgba(), hsl(), hsla(): commas or spaces between, an optional "/ alpha" (dropped).
std::optional<QColor> functionalColor(const QString& name, const QString& arguments)
{
    QString args = arguments;
    if (const qsizetype slash = args.indexOf(QLatin1Char('/')); slash >= 0)
        args.truncate(slash);
    QStringList parts = args.split(QRegularExpression(QStringLiteral("[\\s,]+")), Qt::SkipEmptyParts);
    if (parts.size() == 4)
        parts.removeLast();  // the legacy alpha
    if (parts.size() != 3)
        return std::nullopt;
    const auto clamp01 = [](double v) { return std::clamp(v, 0.0, 1.0); };
    if (name.startsWith(QLatin1String("rgb"))) {
        double channel[3];
        for (int i = 0; i < 3; ++i) {
            const auto v = colorChannel(parts[i], 255.0);
            if (!v)
                return std::nullopt;
            channel[i] = std::clamp(*v, 0.0, 255.0);
        }
        return QColor(int(std::lround(channel[0])), int(std::lround(channel[1])), int(std::lround(channel[2])));  // 8 bits, as files keep them
    }
    QString hue = parts[0];
    if (hue.endsWith(QLatin1String("deg")))
        hue.chop(3);
    const auto h = colorChannel(hue, 360.0), s = colorChannel(parts[1], 1.0), l = colorChannel(parts[2], 1.0);
    if (!h || !s || !l || !parts[1].endsWith(QLatin1Char('%')) || !parts[2].endsWith(QLatin1Char('%')))
        return std::nullopt;
    const double turn = std::fmod(std::fmod(*h, 360.0) + 360.0, 360.0) / 360.0;
    const QColor c = QColor::fromHslF(float(turn), float(clamp01(*s)), float(clamp01(*l))).toRgb();
    return QColor(c.red(), c.green(), c.blue());  // 8 bits, as files keep them
}

std::optional<QColor> color(const QString& text)
{
    const QString t = text.trimmed().toLower();
    if (t.startsWith(QLatin1Char('#'))) {
        const QString hex = t.mid(1);
        bool ok = false;
        const uint v = hex.toUInt(&ok, 16);
        if (!ok)
            return std::nullopt;
        switch (hex.size()) {
        case 3: return QColor(int(v >> 8 & 0xf) * 17, int(v >> 4 & 0xf) * 17, int(v & 0xf) * 17);
        case 4: return QColor(int(v >> 12 & 0xf) * 17, int(v >> 8 & 0xf) * 17, int(v >> 4 & 0xf) * 17);  // #rgba
        case 6: return QColor(int(v >> 16 & 0xff), int(v >> 8 & 0xff), int(v & 0xff));
        case 8: return QColor(int(v >> 24 & 0xff), int(v >> 16 & 0xff), int(v >> 8 & 0xff));  // #rrggbbaa
        default: return std::nullopt;
        }
    }
    if (const qsizetype open = t.indexOf(QLatin1Char('(')); open > 0 && t.endsWith(QLatin1Char(')'))) {
        const QString name = t.left(open).trimmed();
        if (name == QLatin1String("rgb") || name == QLatin1String("rgba") || name == QLatin1String("hsl") ||
            name == QLatin1String("hsla"))
            return functionalColor(name, t.mid(open + 1, t.size() - open - 2));
        return std::nullopt;
    }
    if (t == QLatin1String("transparent"))
        return std::nullopt;
    const QColor named = QColor::fromString(t);  // the SVG colour keywords
    if (!named.isValid())
        return std::nullopt;
    QColor opaque = named.toRgb();
    opaque.setAlpha(255);
    return opaque;
}

}  // namespace

double Affine::meanScale() const
{
    return std::sqrt(std::abs(a * d - b * c));
}

Affine operator*(const Affine& o, const Affine& i)
{
    return {o.a * i.a + o.c * i.b, o.b * i.a + o.d * i.b, o.a * i.c + o.c * i.d,
            o.b * i.c + o.d * i.d, o.a * i.e + o.c * i.f + o.e, o.b * i.e + o.d * i.f + o.f};
}

Affine translation(double x, double y)
{
    return {1, 0, 0, 1, x, y};
}

Affine scaling(double x, double y)
{
    return {x, 0, 0, y, 0, 0};
}

std::optional<Affine> parseTransform(const QString& text)
{
    Affine result;
    qsizetype i = 0;
    const auto skip = [&] {
        while (i < text.size() && (text[i].isSpace() || text[i] == QLatin1Char(',')))
            ++i;
    };
    for (skip(); i < text.size(); skip()) {
        const qsizetype nameStart = i;
        while (i < text.size() && text[i].isLetter())
            ++i;
        const QString name = text.mid(nameStart, i - nameStart).toLower();
        while (i < text.size() && text[i].isSpace())
            ++i;
        if (name.isEmpty() || i >= text.size() || text[i] != QLatin1Char('('))
            return std::nullopt;
        const qsizetype close = text.indexOf(QLatin1Char(')'), i);
        if (close < 0)
            return std::nullopt;
        const auto values = numbers(text.mid(i + 1, close - i - 1));
        if (!values)
            return std::nullopt;
        const auto step = transformFunction(name, *values);
        if (!step)
            return std::nullopt;
        result = result * *step;  // the list applies right to left
        i = close + 1;
    }
    return result;
}

std::optional<Length> parseLength(const QString& text)
{
    const QString t = text.trimmed();
    qsizetype end = t.size();
    while (end > 0 && (t[end - 1].isLetter() || t[end - 1] == QLatin1Char('%')))
        --end;
    if (end > 0 && (t[end - 1] == QLatin1Char('e') || t[end - 1] == QLatin1Char('E')))
        return std::nullopt;  // "1e" is no number
    bool ok = false;
    const double v = t.left(end).trimmed().toDouble(&ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return Length{v, t.mid(end).toLower()};
}

std::optional<double> pixelsPerUnit(const QString& unit)
{
    if (unit.isEmpty() || unit == QLatin1String("px"))
        return 1.0;
    if (unit == QLatin1String("in"))
        return 96.0;
    if (unit == QLatin1String("mm"))
        return 96.0 / 25.4;
    if (unit == QLatin1String("cm"))
        return 960.0 / 25.4;
    if (unit == QLatin1String("q"))
        return 96.0 / 101.6;
    if (unit == QLatin1String("pt"))
        return 96.0 / 72.0;
    if (unit == QLatin1String("pc"))
        return 16.0;
    return std::nullopt;
}

double unitRatio(const QString& from, const QString& to)
{
    const auto same = [](const QString& u) { return u.isEmpty() ? QStringLiteral("px") : u; };
    if (same(from) == same(to))
        return 1.0;
    if (same(from) == QLatin1String("cm") && same(to) == QLatin1String("mm"))
        return 10.0;  // exact, as 72 pt to the inch below
    if (same(from) == QLatin1String("pt") && same(to) == QLatin1String("in"))
        return 1.0 / 72.0;
    return pixelsPerUnit(from).value_or(1.0) / pixelsPerUnit(to).value_or(1.0);
}

std::optional<Paint> parsePaint(const QString& text)
{
    QString t = text.trimmed();
    if (t.compare(QLatin1String("none"), Qt::CaseInsensitive) == 0)
        return Paint{Paint::Kind::None, {}};
    if (t.startsWith(QLatin1String("url("), Qt::CaseInsensitive)) {
        const qsizetype close = t.indexOf(QLatin1Char(')'));
        const QString fallback = close < 0 ? QString() : t.mid(close + 1).trimmed();
        if (!fallback.isEmpty())
            return parsePaint(fallback);
        return Paint{Paint::Kind::Other, {}};
    }
    if (t.compare(QLatin1String("currentcolor"), Qt::CaseInsensitive) == 0)
        return Paint{Paint::Kind::Other, {}};
    if (const auto c = color(t))
        return Paint{Paint::Kind::Color, *c};
    return std::nullopt;
}

QHash<QString, QString> parseStyle(const QString& declarations)
{
    QHash<QString, QString> out;
    for (const QString& declaration : declarations.split(QLatin1Char(';'), Qt::SkipEmptyParts)) {
        const qsizetype colon = declaration.indexOf(QLatin1Char(':'));
        if (colon <= 0)
            continue;
        QString value = declaration.mid(colon + 1).trimmed();
        if (value.endsWith(QLatin1String("!important"), Qt::CaseInsensitive))
            value = value.chopped(10).trimmed();
        out.insert(declaration.left(colon).trimmed().toLower(), value);
    }
    return out;
}

}  // namespace curves::io::svg
