#include "engine/elliptic_arc.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace curves::engine {

Vec3 EllipticArc::point(double t) const
{
    return centre + u * std::cos(t) + v * std::sin(t);
}

std::vector<CubicBezier> arcCubics(const EllipticArc& arc, double tolerance)
{
    std::vector<CubicBezier> out;
    if (arc.sweep == 0.0 || !std::isfinite(arc.sweep))
        return out;
    const double r = std::max(arc.u.norm(), arc.v.norm());
    const double widest = r > 0 && tolerance > 0 ? std::min(std::numbers::pi / 2.0, std::pow(tolerance / (2.4e-5 * r), 1.0 / 6.0))
                                                 : std::numbers::pi / 2.0;
    // at most a million pieces, whatever the tolerance asks
    const double count = std::min(1e6, std::max(1.0, std::ceil(std::abs(arc.sweep) / widest - 1e-12)));
    const int pieces = int(count);
    const double step = arc.sweep / pieces, k = 4.0 / 3.0 * std::tan(step / 4.0);
    out.reserve(std::size_t(pieces));
    const auto tangent = [&](double t) { return Vec3(-arc.u * std::sin(t) + arc.v * std::cos(t)); };
    Vec3 from = arc.point(arc.start);
    for (int j = 0; j < pieces; ++j) {
        const double a = arc.start + j * step, b = a + step;
        const Vec3 to = arc.point(b);
        out.push_back({from, from + k * tangent(a), to - k * tangent(b), to});
        from = to;
    }
    return out;
}

}  // namespace curves::engine
