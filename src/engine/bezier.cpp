#include "engine/bezier.h"

namespace curves::engine {

Vec3 CubicBezier::derivative(double t) const
{
    const double s = 1.0 - t;
    const Vec3 d0 = c1 - p0, d1 = c2 - c1, d2 = p3 - c2;
    return 3.0 * (s * s * d0 + 2.0 * s * t * d1 + t * t * d2);
}

Vec3 CubicBezier::secondDerivative(double t) const
{
    const Vec3 e0 = c2 - 2.0 * c1 + p0, e1 = p3 - 2.0 * c2 + c1;
    return 6.0 * ((1.0 - t) * e0 + t * e1);
}

std::pair<CubicBezier, CubicBezier> CubicBezier::split(double t) const
{
    const double s = 1.0 - t;
    const Vec3 a = s * p0 + t * c1, b = s * c1 + t * c2, c = s * c2 + t * p3;
    const Vec3 ab = s * a + t * b, bc = s * b + t * c;
    const Vec3 mid = s * ab + t * bc;
    return {CubicBezier{p0, a, ab, mid}, CubicBezier{mid, bc, c, p3}};
}

CubicBezier CubicBezier::subsegment(double t0, double t1) const
{
    if (t0 <= 0.0 && t1 >= 1.0)
        return *this;
    // right part from t0, then the left part of that up to the rescaled t1
    const CubicBezier right = t0 > 0.0 ? split(t0).second : *this;
    const double u = t0 < 1.0 ? (t1 - t0) / (1.0 - t0) : 1.0;
    CubicBezier piece = u < 1.0 ? right.split(u).first : right;
    // pin the ends to the exact evaluations, so consecutive pieces share end points bit for bit
    piece.p0 = t0 > 0.0 ? point(t0) : p0;
    piece.p3 = t1 < 1.0 ? point(t1) : p3;
    return piece;
}

}  // namespace curves::engine
