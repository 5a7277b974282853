#include "engine/analysis.h"

#include <cmath>

namespace curves::engine {

namespace {

// Roots in (0, 1) of a t² + b t + c (one coordinate of a Bézier's derivative / 3).
int quadraticRoots(double a, double b, double c, double (&roots)[2])
{
    int count = 0;
    auto keep = [&](double t) {
        if (t > 0.0 && t < 1.0)
            roots[count++] = t;
    };
    const double scale = std::max({std::abs(a), std::abs(b), std::abs(c)});
    if (scale == 0.0)
        return 0;
    if (std::abs(a) <= 1e-14 * scale) {  // linear
        if (b != 0.0)
            keep(-c / b);
        return count;
    }
    const double disc = b * b - 4.0 * a * c;
    if (disc < 0.0)
        return 0;
    // numerically stable pair: q = -(b + sign(b) sqrt(disc)) / 2, roots q/a and c/q
    const double q = -0.5 * (b + std::copysign(std::sqrt(disc), b));
    keep(q / a);
    if (q != 0.0)
        keep(c / q);
    return count;
}

}  // namespace

Box boundingBox(const PiecewiseCurve& curve)
{
    return boundingBox(std::span<const CubicBezier>(curve.bezier()));
}

Box boundingBox(std::span<const Vec3> points)
{
    Box box;
    for (const Vec3& p : points)
        box.include(p);
    return box;
}

Box controlBox(std::span<const CubicBezier> pieces)
{
    Box box;
    for (const CubicBezier& z : pieces)
        for (const Vec3* p : {&z.p0, &z.c1, &z.c2, &z.p3})
            box.include(*p);
    return box;
}

Box boundingBox(std::span<const CubicBezier> pieces)
{
    Box box;
    for (const CubicBezier& z : pieces) {
        box.include(z.p0);
        box.include(z.p3);
        const Vec3 d0 = z.c1 - z.p0, d1 = z.c2 - z.c1, d2 = z.p3 - z.c2;
        for (int axis = 0; axis < 3; ++axis) {
            // a coordinate can only leave the hull of its end points if a control does
            const double lo = std::min(z.p0[axis], z.p3[axis]), hi = std::max(z.p0[axis], z.p3[axis]);
            if (z.c1[axis] >= lo && z.c1[axis] <= hi && z.c2[axis] >= lo && z.c2[axis] <= hi)
                continue;
            double roots[2];
            const int n = quadraticRoots(d0[axis] - 2.0 * d1[axis] + d2[axis], 2.0 * (d1[axis] - d0[axis]),
                                         d0[axis], roots);
            for (int r = 0; r < n; ++r)
                box.include(z.point(roots[r]));
        }
    }
    return box;
}

}  // namespace curves::engine
