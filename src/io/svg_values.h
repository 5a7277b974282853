#pragma once
// The values of SVG attributes the importer reads: transform lists, lengths with units, paint
// (colours) and style declarations. Each parser gives nothing for text it cannot read.

#include "engine/curve_spec.h"

#include <QColor>
#include <QHash>
#include <QString>

#include <optional>

namespace curves::io::svg {

// x' = a x + c y + e, y' = b x + d y + f: SVG's matrix(a b c d e f).
struct Affine {
    double a = 1, b = 0, c = 0, d = 1, e = 0, f = 0;
    [[nodiscard]] engine::Vec3 map(const engine::Vec3& p) const
    {
        return {a * p.x() + c * p.y() + e, b * p.x() + d * p.y() + f, 0.0};
    }
    // How much lengths grow on average (the square root of the area's factor): for stroke widths.
    [[nodiscard]] double meanScale() const;
    friend bool operator==(const Affine&, const Affine&) = default;
};
// The map that applies `inner` first, then `outer`.
[[nodiscard]] Affine operator*(const Affine& outer, const Affine& inner);
[[nodiscard]] Affine translation(double x, double y);
[[nodiscard]] Affine scaling(double x, double y);

// A transform list: matrix, translate, scale, rotate (about a point too), skewX, skewY, in any
// number, separated by whitespace or commas. Rotations by multiples of 90° are exact.
[[nodiscard]] std::optional<Affine> parseTransform(const QString& text);

struct Length {
    double value = 0.0;
    QString unit;  // as written, lower case: "", "px", "mm", "cm", "in", "pt", "pc", "q", "%", "em", ...
};
[[nodiscard]] std::optional<Length> parseLength(const QString& text);
// CSS pixels per unit (96 to the inch; "" is px); nothing for units relative to a font or a box.
[[nodiscard]] std::optional<double> pixelsPerUnit(const QString& unit);
// How many of `to` make one `from`: exactly 1 for the same unit.
[[nodiscard]] double unitRatio(const QString& from, const QString& to);

struct Paint {
    enum class Kind { None, Color, Other };  // Other: a gradient, a pattern, currentColor unresolved
    Kind kind = Kind::None;
    QColor color;  // opaque
};
// "none", "#rgb", "#rrggbb", "#rrggbbaa", a colour keyword, rgb()/rgba() in numbers or percent,
// hsl()/hsl(), "url(#id) fallback", "currentColor" (as Other).
[[nodiscard]] std::optional<Paint> parsePaint(const QString& text);

// "stroke:#f00; fill:none": the declarations by property name (lower case, values trimmed).
[[nodiscard]] QHash<QString, QString> parseStyle(const QString& declarations);

}  // namespace curves::io::svg
