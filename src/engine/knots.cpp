#include "engine/knots.h"

namespace curves::engine {

std::vector<double> knotIntervals(const std::vector<Vec3>& points, bool closed, Parameterization p)
{
    const std::size_t n = points.size();
    std::vector<double> h;
    if (n < 2)
        return h;
    h.reserve(closed ? n : n - 1);
    for (std::size_t i = 0; i + 1 < n; ++i)
        h.push_back(knotInterval(points[i], points[i + 1], p));
    if (closed)
        h.push_back(knotInterval(points[n - 1], points[0], p));
    return h;
}

}  // namespace curves::engine
