#include "engine/bspline.h"

#include <algorithm>

namespace curves::engine {

namespace {

// The blossom f(u1, u2, u3) of the span's polynomial (de Boor, level r uses argument u_r).
Vec3 blossom(const Vec3 (&P)[4], const double (&k)[6], const double (&u)[3])
{
    Vec3 d[4] = {P[0], P[1], P[2], P[3]};
    for (int r = 1; r <= 3; ++r)
        for (int j = 3; j >= r; --j) {
            const double lo = k[j - 1], hi = k[j + 3 - r];
            const double alpha = (u[r - 1] - lo) / (hi - lo);
            d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
        }
    return d[3];
}

}  // namespace

CubicBezier bsplineSpan(const Vec3 (&P)[4], const double (&knots)[6])
{
    const double a = knots[2], b = knots[3];
    return {blossom(P, knots, {a, a, a}), blossom(P, knots, {a, a, b}),
            blossom(P, knots, {a, b, b}), blossom(P, knots, {b, b, b})};
}

CubicBezier bsplineSegment(const CurveSpec& spec, int segment)
{
    const int n = static_cast<int>(spec.points.size());
    Vec3 P[4];
    double knots[6];
    if (spec.closed) {
        for (int j = 0; j < 4; ++j)
            P[j] = spec.points[static_cast<std::size_t>((segment + j) % n)];
        for (int j = 0; j < 6; ++j)
            knots[j] = j - 2.0;
    } else {
        // clamped knot vector U[m] = clamp(m - 3, 0, n - 3); span `segment` is U[s]..U[s+1], s = segment + 3
        const int s = segment + 3;
        for (int j = 0; j < 4; ++j)
            P[j] = spec.points[static_cast<std::size_t>(s - 3 + j)];
        for (int j = 0; j < 6; ++j)
            knots[j] = std::clamp(s - 2 + j - 3, 0, n - 3);
    }
    CubicBezier z = bsplineSpan(P, knots);
    if (!spec.closed) {  // a clamped curve passes exactly through its end points
        if (segment == 0)
            z.p0 = spec.points.front();
        if (segment == n - 4)
            z.p3 = spec.points.back();
    }
    return z;
}

}  // namespace curves::engine
