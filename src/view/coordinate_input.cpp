#include "view/coordinate_input.h"

#include <QCoreApplication>
#include <QRegularExpression>

#include <cmath>
#include <numbers>

namespace curves::view {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("CoordinateInput", text);
}

QString expected()
{
    return tr("type x, y (or x, y, z), @dx, dy for a step from the last point, or distance<angle (@distance<angle from the last point)");
}

std::optional<double> number(const QString& text)
{
    bool ok = false;
    const double v = text.trimmed().toDouble(&ok);  // C locale: the dot is the decimal point
    return ok && std::isfinite(v) ? std::optional<double>(v) : std::nullopt;
}

}  // namespace

bool startsCoordinates(const QString& keyText)
{
    if (keyText.size() != 1)
        return false;
    const QChar c = keyText.front();
    return c.isDigit() || c == QLatin1Char('-') || c == QLatin1Char('+') || c == QLatin1Char('.') || c == QLatin1Char('@');
}

ParsedCoordinates parseCoordinates(const QString& input, const Projection& view, const engine::Vec3& last)
{
    QString text = input.trimmed();
    const bool relative = text.startsWith(QLatin1Char('@'));
    if (relative)
        text = text.mid(1).trimmed();
    if (text.isEmpty())
        return {std::nullopt, tr("Nothing typed: ") + expected()};
    const engine::Vec3 base = relative ? last : engine::Vec3::Zero();
    if (text.contains(QLatin1Char('<'))) {
        const QStringList parts = text.split(QLatin1Char('<'));
        const auto r = parts.size() == 2 ? number(parts[0]) : std::nullopt;
        const auto a = parts.size() == 2 ? number(parts[1]) : std::nullopt;
        if (!r || !a)
            return {std::nullopt, tr("\"%1\" is not a distance<angle: ").arg(input) + expected()};
        const double radians = *a * std::numbers::pi / 180.0;
        engine::Vec3 p = base;
        p[view.horizontal()] += *r * std::cos(radians);
        p[view.vertical()] += *r * std::sin(radians);
        return {p, {}};
    }
    static const QRegularExpression separators(QStringLiteral("\\s*[,;]\\s*|\\s+"));
    const QStringList parts = text.split(separators, Qt::SkipEmptyParts);
    std::vector<double> values;
    for (const QString& part : parts) {
        const auto v = number(part);
        if (!v)
            return {std::nullopt, tr("\"%1\" is not a number: ").arg(part) + expected()};
        values.push_back(*v);
    }
    if (values.size() == 3)
        return {base + engine::Vec3(values[0], values[1], values[2]), {}};
    if (values.size() != 2)
        return {std::nullopt, tr("%1 numbers typed, 2 or 3 needed: ").arg(values.size()) + expected()};
    engine::Vec3 p = base;
    p[view.horizontal()] += values[0];
    p[view.vertical()] += values[1];
    return {p, {}};
}

}  // namespace curves::view
