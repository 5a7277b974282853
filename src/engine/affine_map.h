#pragma once
// Affine maps of whole curves (move, rotate, scale, mirror) and which kinds they map exactly.
// A kind is invariant under a map when the curve solved from the mapped points is the mapped
// curve: every cubic kind with uniform knots under any affine map; chordal and centripetal knots
// and Hobby's splines under similarities only (their knot intervals, or chords and angles, are
// distances); graph kinds y(x) only under maps
// x' = a x + b (a > 0), y' = c y + d x + e, which keep x increasing and a graph a graph.

#include "engine/curve_spec.h"

#include <Eigen/Core>

namespace curves::engine {

struct AffineMap {
    Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();
    Vec3 offset = Vec3::Zero();

    [[nodiscard]] Vec3 operator()(const Vec3& p) const { return linear * p + offset; }
    // this map after `first`
    [[nodiscard]] AffineMap after(const AffineMap& first) const { return {linear * first.linear, linear * first.offset + offset}; }
};

[[nodiscard]] AffineMap translation(const Vec3& offset);
// About the axis through `centre` along `axis` (need not be unit length), counter-clockwise
// looking down the axis.
[[nodiscard]] AffineMap rotation(double radians, const Vec3& centre, const Vec3& axis = Vec3::UnitZ());
[[nodiscard]] AffineMap scaling(const Vec3& factors, const Vec3& centre);
// Reflection in the plane through `a` and `b` that contains the z direction (in 2-D: the line a-b).
// a == b gives the identity.
[[nodiscard]] AffineMap mirror(const Vec3& a, const Vec3& b);

// True when the map is a similarity: linear = s R with R orthogonal (a reflection allowed),
// within `tolerance` relative to s.
[[nodiscard]] bool isSimilarity(const AffineMap& map, double tolerance = 1e-12);

enum class MapFit {
    Exact,     // the mapped curve is this kind's curve through the mapped points
    Reshapes,  // the points map, but the kind re-solves a (slightly) different curve through them
    Breaks,    // a graph kind whose x would stop increasing: the mapped points are not a graph
};
// How `map` suits a curve of `spec`. A 2-D curve sees only the map's x-y part (z stays 0).
[[nodiscard]] MapFit mapFit(const CurveSpec& spec, const AffineMap& map);

// `spec` under `map`: points mapped; Hermite tangents, clamped end derivatives and end slopes
// mapped as the kind's derivatives transform (dP/du in chordal knots scales with 1/s, in
// centripetal with 1/sqrt(s)). A 2-D curve keeps z = 0. When mapFit() is Exact, the solved curve
// of the result is the mapped curve (up to rounding).
[[nodiscard]] CurveSpec mappedSpec(const CurveSpec& spec, const AffineMap& map);

// The map as a 2-D curve sees it: the x-y block, z untouched.
[[nodiscard]] AffineMap planePart(const AffineMap& map);

}  // namespace curves::engine
