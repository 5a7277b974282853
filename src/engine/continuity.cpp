#include "engine/continuity.h"

#include "engine/analysis.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace curves::engine {

namespace {

// The curvature vector and |P'| at (segment, t).
struct Bend {
    Vec3 vector = Vec3::Zero();
    double speed = 0.0;
};

Bend bendAt(const PiecewiseCurve& curve, int segment, double t)
{
    const Vec3 d1 = curve.derivative(segment, t), d2 = curve.secondDerivative(segment, t);
    const double speed = d1.norm();
    if (!(speed > 0.0) || !std::isfinite(speed))
        return {};
    const Vec3 tangent = d1 / speed;
    const Vec3 k = (d2 - d2.dot(tangent) * tangent) / (speed * speed);
    return {k.allFinite() ? k : Vec3::Zero(), speed};
}

Joint measure(const PiecewiseCurve& curve, int before, int after, double size, const ContinuityTolerances& tolerances)
{
    Joint j;
    j.before = before;
    j.after = after;
    j.gap = (curve.point(before, 1.0) - curve.point(after, 0.0)).norm();
    const Vec3 d0 = curve.derivative(before, 1.0), d1 = curve.derivative(after, 0.0);
    // a tangent this much shorter than the other's is a cusp for practical purposes
    const double longer = std::max(d0.norm(), d1.norm());
    j.tangentsDefined = longer > 0.0 && std::min(d0.norm(), d1.norm()) > 1e-12 * longer;
    if (j.tangentsDefined)
        j.angle = std::atan2(d0.cross(d1).norm(), d0.dot(d1));  // stable for small and for obtuse angles
    const Bend b0 = bendAt(curve, before, 1.0), b1 = bendAt(curve, after, 0.0);
    j.curvatureBefore = b0.vector.norm();
    j.curvatureAfter = b1.vector.norm();
    const double larger = std::max(j.curvatureBefore, j.curvatureAfter);
    j.curvatureJump = larger > 0.0 ? (b0.vector - b1.vector).norm() / larger : 0.0;
    if (!std::isfinite(j.curvatureJump))
        j.curvatureJump = 0.0;
    if (!(j.gap <= tolerances.gap * std::max(size, 1e-300)))
        j.level = Joint::Level::None;
    else if (!j.tangentsDefined || j.angle > tolerances.angle)
        j.level = Joint::Level::G0;
    else if (j.curvatureJump > tolerances.curvature)
        j.level = Joint::Level::G1;
    else
        j.level = Joint::Level::G2;
    return j;
}

}  // namespace

std::vector<Joint> joints(const PiecewiseCurve& curve, const ContinuityTolerances& tolerances)
{
    std::vector<Joint> out;
    const int n = curve.segmentCount();
    if (n < 1)
        return out;
    const Box box = controlBox(curve.bezier());
    const double size = box.isEmpty() ? 0.0 : (box.max - box.min).norm();
    out.reserve(std::size_t(n));
    for (int i = 1; i < n; ++i)
        out.push_back(measure(curve, i - 1, i, size, tolerances));
    if (curve.closed())
        out.push_back(measure(curve, n - 1, 0, size, tolerances));
    return out;
}

}  // namespace curves::engine
