#pragma once
// The document's value types: what a project file holds, with no behaviour and no QObject.

#include "engine/curve_spec.h"

#include <QColor>
#include <QMetaType>
#include <QString>

#include <compare>
#include <functional>
#include <optional>
#include <vector>

namespace curves::model {

// A curve's identity for the whole session: never reused, never a row number or a pointer.
struct CurveId {
    quint64 value = 0;
    [[nodiscard]] bool isValid() const noexcept { return value != 0; }
    friend auto operator<=>(const CurveId&, const CurveId&) = default;
};

enum class Units { Millimetres, Inches, Pixels };
[[nodiscard]] QString unitsName(Units units);  // "mm", "in", "px"
[[nodiscard]] std::optional<Units> unitsFromName(const QString& name);
[[nodiscard]] double millimetresPerUnit(Units units);  // px: 96 per inch (CSS)

struct CurveStyle {
    QColor color = QColor(0x1f, 0x77, 0xb4);
    double width = 0.35;  // stroke width in document units
    friend bool operator==(const CurveStyle&, const CurveStyle&) = default;
};

struct CurveData {
    CurveId id;
    QString name;
    engine::CurveSpec spec;
    CurveStyle style;
    bool visible = true;
    bool locked = false;
    friend bool operator==(const CurveData&, const CurveData&) = default;
};

struct Project {
    QString title;
    Units units = Units::Millimetres;
    std::vector<CurveData> curves;
    friend bool operator==(const Project&, const Project&) = default;
};

// A curve's options without its points: what a property edit changes (and what its undo entry
// stores, so a tension drag on a 100,000-point curve does not copy the points).
struct CurveProperties {
    engine::CurveKind kind = engine::CurveKind::Natural;
    bool closed = false;
    engine::Parameterization parameterization = engine::Parameterization::Uniform;
    double tension = 0.0;
    engine::EndCondition start, end;
    std::vector<double> tensions;  // a Hobby spline's, one a point (or none)
    friend bool operator==(const CurveProperties&, const CurveProperties&) = default;
};
[[nodiscard]] inline CurveProperties propertiesOf(const engine::CurveSpec& s)
{
    return {s.kind, s.closed, s.parameterization, s.tension, s.start, s.end, s.tensions};
}
[[nodiscard]] inline engine::CurveSpec withProperties(engine::CurveSpec s, const CurveProperties& p)
{
    s.kind = p.kind;
    s.closed = p.closed;
    s.parameterization = p.parameterization;
    s.tension = p.tension;
    s.start = p.start;
    s.end = p.end;
    s.tensions = p.tensions;
    return s;
}

// The same value with -0.0 turned into +0.0, the form every coordinate in a document takes (JSON
// keeps no sign on zero, so this is what makes save -> load exact bit for bit).
[[nodiscard]] inline double canonical(double v) noexcept
{
    return v == 0.0 ? 0.0 : v;
}
[[nodiscard]] inline engine::Vec3 canonical(const engine::Vec3& v) noexcept
{
    return {canonical(v.x()), canonical(v.y()), canonical(v.z())};
}

// The colours new curves cycle through (a colour-blind-safe categorical palette).
[[nodiscard]] QColor paletteColor(int index);

}  // namespace curves::model

template <>
struct std::hash<curves::model::CurveId> {
    std::size_t operator()(const curves::model::CurveId& id) const noexcept { return std::hash<quint64>{}(id.value); }
};

Q_DECLARE_METATYPE(curves::model::CurveId)
