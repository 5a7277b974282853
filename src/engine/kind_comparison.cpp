#include "engine/kind_comparison.h"

#include "engine/piecewise_curve.h"

#include <variant>

namespace curves::engine {

namespace {

// The single polynomial is shown up to this many points: beyond, its wiggles hide everything.
constexpr std::size_t comparedPolynomialPoints = 16;

bool xIncreasing(const std::vector<Vec3>& points)
{
    for (std::size_t i = 1; i < points.size(); ++i)
        if (!(points[i].x() > points[i - 1].x()))
            return false;
    return true;
}

}  // namespace

std::vector<Vec3> shapingPoints(const CurveSpec& spec)
{
    if (spec.kind != CurveKind::Bezier)
        return spec.points;
    std::vector<Vec3> anchors;
    for (std::size_t i = 0; i < spec.points.size(); i += 3)
        anchors.push_back(spec.points[i]);
    return anchors;
}

std::vector<KindGhost> comparedKinds(const CurveSpec& spec)
{
    CurveSpec base;
    base.points = shapingPoints(spec);
    base.closed = spec.closed && base.points.size() >= 3;
    base.dimension = spec.dimension;
    const bool graph = !base.closed && spec.dimension == 2 && xIncreasing(base.points);
    const Parameterization knots = usesParameterization(spec.kind) ? spec.parameterization : Parameterization::Centripetal;

    std::vector<KindGhost> ghosts;
    const auto offer = [&](CurveKind kind, std::string label, Parameterization p, double tension) {
        if (kind == spec.kind && (!usesParameterization(kind) || p == spec.parameterization))
            return;
        CurveSpec s = base;
        s.kind = kind;
        s.parameterization = usesParameterization(kind) ? p : Parameterization::Uniform;
        s.tension = tension;
        if (std::holds_alternative<PiecewiseCurve>(PiecewiseCurve::build(s)))
            ghosts.push_back({kind, std::move(label), std::move(s)});
    };
    const std::string knotsName = knots == Parameterization::Uniform ? "" : ", " + std::string(parameterizationName(knots));
    offer(CurveKind::Natural, "natural" + knotsName, knots, 0.0);
    offer(CurveKind::CatmullRom, "Catmull-Rom, centripetal", Parameterization::Centripetal, 0.0);
    offer(CurveKind::Cardinal, "cardinal, tension 0.5", Parameterization::Uniform, 0.5);
    if (spec.dimension == 2)
        offer(CurveKind::Hobby, "Hobby", Parameterization::Uniform, 0.0);
    if (graph && base.points.size() <= comparedPolynomialPoints)
        offer(CurveKind::Polynomial, "polynomial", Parameterization::Uniform, 0.0);
    return ghosts;
}

}  // namespace curves::engine
