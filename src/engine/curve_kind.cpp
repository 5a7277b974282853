#include "engine/curve_kind.h"

namespace curves::engine {

namespace {
struct KindNames {
    CurveKind kind;
    std::string_view name;
    std::string_view title;
};
constexpr KindNames kindTable[] = {
    {CurveKind::Polynomial, "polynomial", "interpolating polynomial"},
    {CurveKind::Function, "function", "function spline"},
    {CurveKind::Natural, "natural", "natural cubic spline"},
    {CurveKind::Hermite, "hermite", "Hermite spline"},
    {CurveKind::CatmullRom, "catmull-rom", "Catmull-Rom spline"},
    {CurveKind::Cardinal, "cardinal", "cardinal spline"},
    {CurveKind::Bezier, "bezier", "Bézier curve"},
    {CurveKind::BSpline, "bspline", "B-spline"},
    {CurveKind::Hobby, "hobby", "Hobby spline"},
};
constexpr std::string_view parameterizationNames[] = {"uniform", "chordal", "centripetal"};
}  // namespace

std::string_view kindName(CurveKind kind) noexcept
{
    for (const KindNames& k : kindTable)
        if (k.kind == kind)
            return k.name;
    return "unknown";
}

std::string_view kindTitle(CurveKind kind) noexcept
{
    for (const KindNames& k : kindTable)
        if (k.kind == kind)
            return k.title;
    return "curve";
}

std::optional<CurveKind> kindFromName(std::string_view name) noexcept
{
    for (const KindNames& k : kindTable)
        if (k.name == name)
            return k.kind;
    return std::nullopt;
}

std::string_view parameterizationName(Parameterization p) noexcept
{
    return parameterizationNames[static_cast<int>(p)];
}

std::optional<Parameterization> parameterizationFromName(std::string_view name) noexcept
{
    for (Parameterization p : allParameterizations)
        if (parameterizationName(p) == name)
            return p;
    return std::nullopt;
}

int minimumPoints(CurveKind kind, bool closed) noexcept
{
    switch (kind) {
    case CurveKind::Bezier: return closed ? 3 : 4;
    case CurveKind::BSpline: return closed ? 3 : 4;
    default: return closed ? 3 : 2;
    }
}

}  // namespace curves::engine
