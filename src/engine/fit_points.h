#pragma once
// What both fits (fit_bezier.cpp, fit_bspline.cpp) do to their points first. Internal to the engine.

#include "engine/curve_spec.h"

#include <vector>

namespace curves::engine::fit_detail {

inline std::size_t at(int i)
{
    return std::size_t(i);
}

// The points without repeats (a repeated point has no direction), and without a closing copy of
// the first when the curve is closed.
inline std::vector<Vec3> distinct(const std::vector<Vec3>& points, bool closed)
{
    std::vector<Vec3> out;
    out.reserve(points.size());
    for (const Vec3& p : points)
        if (p.allFinite() && (out.empty() || p != out.back()))
            out.push_back(p);
    if (closed)
        while (out.size() > 1 && out.back() == out.front())
            out.pop_back();
    return out;
}

inline double extentOf(const std::vector<Vec3>& p)
{
    Vec3 lo = p.front(), hi = p.front();
    for (const Vec3& q : p) {
        lo = lo.cwiseMin(q);
        hi = hi.cwiseMax(q);
    }
    return (hi - lo).norm();
}

}  // namespace curves::engine::fit_detail
