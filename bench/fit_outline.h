#pragma once
// The fitting benchmark's data: a digitised smooth outline (three lobes, about 104 wide) of n
// points with Gaussian noise of 0.01 % of its extent, fixed seed; the tolerance is 0.05 %.

#include "engine/curve_spec.h"

#include <cmath>
#include <numbers>
#include <random>
#include <vector>

namespace curves::bench {

inline constexpr double outlineExtent = 104.0;
inline constexpr double fitTolerance = 5e-4 * outlineExtent;

[[nodiscard]] inline std::vector<engine::Vec3> noisyOutline(int n)
{
    std::mt19937_64 rng(2026);
    std::normal_distribution<double> noise(0.0, 1e-4 * outlineExtent);
    std::vector<engine::Vec3> p;
    p.reserve(std::size_t(n));
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        const double r = 40 + 12 * std::cos(3 * a) + 4 * std::sin(5 * a);
        p.emplace_back(r * std::cos(a) + noise(rng), r * std::sin(a) + noise(rng), 0.0);
    }
    return p;
}

}  // namespace curves::bench
