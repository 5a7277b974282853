#include "engine/affine_map.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>

namespace curves::engine {

namespace {

bool is2D(const CurveSpec& spec)
{
    return spec.dimension == 2;
}

AffineMap seenBy(const CurveSpec& spec, const AffineMap& map)
{
    return is2D(spec) ? planePart(map) : map;
}

// The length factor of a map: s for a similarity, the mean factor (a root of |det|) otherwise.
double lengthFactor(const AffineMap& map, bool plane)
{
    if (plane)
        return std::sqrt(std::abs(map.linear.topLeftCorner<2, 2>().determinant()));
    return std::cbrt(std::abs(map.linear.determinant()));
}

// How dP/du at a clamped end scales: u is the knot parameter, whose intervals are distances
// (chordal), their square roots (centripetal) or 1 (uniform).
double derivativeFactor(const CurveSpec& spec, const AffineMap& map)
{
    if (spec.kind != CurveKind::Natural || spec.parameterization == Parameterization::Uniform)
        return 1.0;
    const double s = lengthFactor(map, is2D(spec));
    if (!(s > 0.0))
        return 1.0;
    return spec.parameterization == Parameterization::Chordal ? 1.0 / s : 1.0 / std::sqrt(s);
}

// The slope dy/dx of the direction (1, slope) after the map (a vertical result stays infinite,
// which validation then names).
double mappedSlope(double slope, const Eigen::Matrix3d& l)
{
    return (l(1, 0) + l(1, 1) * slope) / (l(0, 0) + l(0, 1) * slope);
}

bool keepsGraphsExactly(const Eigen::Matrix3d& l)
{
    const double size = l.topLeftCorner<2, 2>().cwiseAbs().maxCoeff();
    return l(0, 0) != 0.0 && std::abs(l(0, 1)) <= 1e-12 * size;
}

// +1 when the mapped x rise strictly, -1 when they fall strictly, 0 otherwise.
int xOrder(const std::vector<Vec3>& points, const AffineMap& map)
{
    if (points.size() < 2)
        return 1;
    int order = 0;
    double previous = map(points.front()).x();
    for (std::size_t i = 1; i < points.size(); ++i) {
        const double x = map(points[i]).x();
        const int step = x > previous ? 1 : (x < previous ? -1 : 0);
        if (step == 0 || (order != 0 && step != order))
            return 0;
        order = step;
        previous = x;
    }
    return order;
}

}  // namespace

AffineMap translation(const Vec3& offset)
{
    return {Eigen::Matrix3d::Identity(), offset};
}

AffineMap rotation(double radians, const Vec3& centre, const Vec3& axis)
{
    const double length = axis.norm();
    if (!(length > 0.0))
        return {};
    Eigen::Matrix3d linear = Eigen::AngleAxisd(radians, axis / length).toRotationMatrix();
    // exact quarter turns: cos(pi/2) is 6e-17, which would leave a graph's x a hair off
    linear = linear.unaryExpr([](double v) { return std::abs(v) < 1e-15 ? 0.0 : v; });
    return {linear, centre - linear * centre};
}

AffineMap scaling(const Vec3& factors, const Vec3& centre)
{
    const Eigen::Matrix3d linear = factors.asDiagonal();
    return {linear, centre - linear * centre};
}

AffineMap mirror(const Vec3& a, const Vec3& b)
{
    const Eigen::Vector3d along(b.x() - a.x(), b.y() - a.y(), 0.0);
    const double length = along.norm();
    if (!(length > 0.0))
        return {};
    const Eigen::Vector3d n = Eigen::Vector3d(-along.y(), along.x(), 0.0) / length;
    const Eigen::Matrix3d linear = Eigen::Matrix3d::Identity() - 2.0 * n * n.transpose();
    const Vec3 onPlane(a.x(), a.y(), 0.0);
    return {linear, onPlane - linear * onPlane};
}

AffineMap planePart(const AffineMap& map)
{
    AffineMap plane;
    plane.linear.topLeftCorner<2, 2>() = map.linear.topLeftCorner<2, 2>();
    plane.offset = Vec3(map.offset.x(), map.offset.y(), 0.0);
    return plane;
}

bool isSimilarity(const AffineMap& map, double tolerance)
{
    const Eigen::Matrix3d gram = map.linear.transpose() * map.linear;
    const double s2 = gram.trace() / 3.0;
    if (!(s2 > 0.0))
        return false;
    return (gram - s2 * Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() <= tolerance * s2;
}

MapFit mapFit(const CurveSpec& spec, const AffineMap& input)
{
    const AffineMap map = seenBy(spec, input);
    if (isGraphKind(spec.kind)) {
        if (xOrder(spec.points, map) == 0)
            return MapFit::Breaks;
        return keepsGraphsExactly(map.linear) ? MapFit::Exact : MapFit::Reshapes;
    }
    // chord lengths and angles: only a similarity maps the curve to the one through the mapped points
    if ((usesParameterization(spec.kind) && spec.parameterization != Parameterization::Uniform) || spec.kind == CurveKind::Hobby) {
        // a 2-D curve's similarity is judged on its plane (its z scale is irrelevant)
        AffineMap judged = map;
        if (is2D(spec))
            judged.linear(2, 2) = lengthFactor(map, true);
        if (!isSimilarity(judged, 1e-12))
            return MapFit::Reshapes;
    }
    return MapFit::Exact;
}

CurveSpec mappedSpec(const CurveSpec& spec, const AffineMap& input)
{
    const AffineMap map = seenBy(spec, input);
    CurveSpec out = spec;
    for (Vec3& p : out.points)
        p = map(p);
    for (Vec3& m : out.tangents)
        m = map.linear * m;
    const double factor = derivativeFactor(spec, map);
    out.start.derivative = factor * (map.linear * spec.start.derivative);
    out.end.derivative = factor * (map.linear * spec.end.derivative);
    if (isGraphKind(spec.kind)) {
        out.start.slope = mappedSlope(spec.start.slope, map.linear);
        out.end.slope = mappedSlope(spec.end.slope, map.linear);
        if (xOrder(spec.points, map) < 0) {
            // a mirrored graph is still a graph, read from the other end
            std::reverse(out.points.begin(), out.points.end());
            std::swap(out.start, out.end);
        }
    }
    if (is2D(spec)) {
        for (Vec3& p : out.points)
            p.z() = 0.0;
        for (Vec3& m : out.tangents)
            m.z() = 0.0;
    }
    return out;
}

}  // namespace curves::engine
