#include "engine/local_spline.h"

#include "engine/bspline.h"
#include "engine/knots.h"

#include <algorithm>

namespace curves::engine {

namespace {

int pointCount(const CurveSpec& spec)
{
    return static_cast<int>(spec.points.size());
}

// Point j of the extended sequence: wrapped when closed, reflected phantoms at open ends.
Vec3 extendedPoint(const CurveSpec& spec, int j)
{
    const int n = pointCount(spec);
    const auto& p = spec.points;
    if (spec.closed)
        return p[static_cast<std::size_t>(((j % n) + n) % n)];
    if (j < 0)
        return 2.0 * p[0] - p[1];
    if (j >= n)
        return 2.0 * p[static_cast<std::size_t>(n - 1)] - p[static_cast<std::size_t>(n - 2)];
    return p[static_cast<std::size_t>(j)];
}

const Vec3& wrappedPoint(const CurveSpec& spec, int j)
{
    const int n = pointCount(spec);
    return spec.points[static_cast<std::size_t>(((j % n) + n) % n)];
}

// Barry-Goldman tangents at p1 and p2 for the segment p1 -> p2, scaled to t in [0, 1].
std::pair<Vec3, Vec3> barryGoldmanTangents(const Vec3& p0, const Vec3& p1, const Vec3& p2,
                                           const Vec3& p3, Parameterization param)
{
    const double d0 = knotInterval(p0, p1, param);
    const double d1 = knotInterval(p1, p2, param);
    const double d2 = knotInterval(p2, p3, param);
    const Vec3 m1 = d1 * ((p1 - p0) / d0 - (p2 - p0) / (d0 + d1) + (p2 - p1) / d1);
    const Vec3 m2 = d1 * ((p2 - p1) / d1 - (p3 - p1) / (d1 + d2) + (p3 - p2) / d2);
    return {m1, m2};
}

CubicBezier catmullRomSegment(const CurveSpec& spec, int i)
{
    const Vec3 p0 = extendedPoint(spec, i - 1), p1 = extendedPoint(spec, i);
    const Vec3 p2 = extendedPoint(spec, i + 1), p3 = extendedPoint(spec, i + 2);
    if (spec.kind == CurveKind::CatmullRom && spec.parameterization != Parameterization::Uniform) {
        const auto [m1, m2] = barryGoldmanTangents(p0, p1, p2, p3, spec.parameterization);
        return fromHermite(p1, m1, p2, m2);
    }
    return fromHermite(p1, cardinalTangent(spec, i), p2, cardinalTangent(spec, i + 1));
}

CubicBezier hermiteSegment(const CurveSpec& spec, int i)
{
    const int n = pointCount(spec);
    const int j = (i + 1) % n;
    return fromHermite(spec.points[static_cast<std::size_t>(i)], spec.tangents[static_cast<std::size_t>(i)],
                       spec.points[static_cast<std::size_t>(j)], spec.tangents[static_cast<std::size_t>(j)]);
}

CubicBezier bezierSegment(const CurveSpec& spec, int i)
{
    return {wrappedPoint(spec, 3 * i), wrappedPoint(spec, 3 * i + 1), wrappedPoint(spec, 3 * i + 2),
            wrappedPoint(spec, 3 * i + 3)};
}

// Lowest and highest segment shaped by point p, before clamping or wrapping.
std::pair<int, int> reach(const CurveSpec& spec, int p)
{
    switch (spec.kind) {
    case CurveKind::Hermite: return {p - 1, p};
    case CurveKind::CatmullRom:
    case CurveKind::Cardinal: return {p - 2, p + 1};
    case CurveKind::Bezier: {
        const int s = p / 3;
        return {p % 3 == 0 ? s - 1 : s, s};
    }
    case CurveKind::BSpline: return {p - 3, p};
    default: return {0, segmentCountFor(spec) - 1};  // global kinds: everything
    }
}

}  // namespace

Vec3 cardinalTangent(const CurveSpec& spec, int i)
{
    const double scale = spec.kind == CurveKind::Cardinal ? (1.0 - spec.tension) / 2.0 : 0.5;
    return scale * (extendedPoint(spec, i + 1) - extendedPoint(spec, i - 1));
}

CubicBezier localSegment(const CurveSpec& spec, int segment)
{
    switch (spec.kind) {
    case CurveKind::Hermite: return hermiteSegment(spec, segment);
    case CurveKind::CatmullRom:
    case CurveKind::Cardinal: return catmullRomSegment(spec, segment);
    case CurveKind::Bezier: return bezierSegment(spec, segment);
    case CurveKind::BSpline: return bsplineSegment(spec, segment);
    default: return {};
    }
}

SegmentRange segmentsShapedBy(const CurveSpec& spec, int firstPoint, int lastPoint)
{
    const int segments = segmentCountFor(spec);
    if (segments <= 0 || lastPoint < firstPoint)
        return {};
    int lo = reach(spec, firstPoint).first;
    int hi = reach(spec, lastPoint).second;
    if (!spec.closed) {
        lo = std::max(lo, 0);
        hi = std::min(hi, segments - 1);
        return hi < lo ? SegmentRange{} : SegmentRange{lo, hi - lo + 1};
    }
    const int count = std::min(hi - lo + 1, segments);
    return {((lo % segments) + segments) % segments, count};
}

}  // namespace curves::engine
