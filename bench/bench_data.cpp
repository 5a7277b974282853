#include "bench_data.h"

#include <cmath>
#include <map>
#include <random>

namespace curves::bench {

const std::vector<engine::Vec3>& smoothPath(int n)
{
    static std::map<int, std::vector<engine::Vec3>> cache;
    auto [it, inserted] = cache.try_emplace(n);
    if (!inserted)
        return it->second;
    std::mt19937_64 rng(2026);
    std::uniform_real_distribution<double> turn(-1.0, 1.0), step(1.0, 3.0);
    double x = 0, y = 0, angle = 0;
    it->second.reserve(std::size_t(n));
    for (int i = 0; i < n; ++i) {
        it->second.emplace_back(x, y, 0.0);
        angle += turn(rng);
        const double s = step(rng);
        x += s * std::cos(angle);
        y += s * std::sin(angle);
    }
    return it->second;
}

engine::CurveSpec naturalSpec(int n, bool closed)
{
    engine::CurveSpec spec;
    spec.kind = engine::CurveKind::Natural;
    spec.closed = closed;
    spec.parameterization = engine::Parameterization::Chordal;
    spec.points = smoothPath(n);
    return spec;
}

std::vector<double> chordalKnots(const std::vector<engine::Vec3>& points, bool closed)
{
    std::vector<double> u(1, 0.0);
    u.reserve(points.size() + 1);
    for (std::size_t i = 0; i + 1 < points.size(); ++i)
        u.push_back(u.back() + (points[i + 1] - points[i]).norm());
    if (closed)
        u.push_back(u.back() + (points.front() - points.back()).norm());
    return u;
}

}  // namespace curves::bench
