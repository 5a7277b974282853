#include "engine/conversion.h"

#include "engine/bezier_nodes.h"

#include <algorithm>

namespace curves::engine {

namespace {

std::vector<Vec3> anchorsOf(const CurveSpec& spec)
{
    std::vector<Vec3> anchors;
    for (std::size_t i = 0; i < spec.points.size(); i += 3)
        anchors.push_back(spec.points[i]);
    return anchors;
}

std::vector<Vec3> bezierPoints(const PiecewiseCurve& curve, bool closed)
{
    std::vector<Vec3> points;
    const auto& pieces = curve.bezier();
    if (pieces.empty())
        return points;
    points.reserve(pieces.size() * 3 + 1);
    points.push_back(pieces.front().p0);
    for (const CubicBezier& z : pieces) {
        points.push_back(z.c1);
        points.push_back(z.c2);
        points.push_back(z.p3);
    }
    if (closed)
        points.pop_back();  // the last anchor is the first point again
    return points;
}

// dP/dt at each point of an interpolating curve, from the segment leaving it (or, at the open end,
// the one arriving).
std::vector<Vec3> curveTangents(const PiecewiseCurve& curve, std::size_t count)
{
    std::vector<Vec3> tangents(count, Vec3::Zero());
    const int segments = curve.segmentCount();
    for (std::size_t i = 0; i < count; ++i) {
        const int s = static_cast<int>(i);
        tangents[i] = s < segments ? curve.derivative(s, 0.0) : curve.derivative(segments - 1, 1.0);
    }
    return tangents;
}

}  // namespace

CurveSpec convertedSpec(const CurveSpec& spec, const PiecewiseCurve& curve, CurveKind target)
{
    CurveSpec out = spec;
    out.kind = target;
    if (target == spec.kind)
        return out;
    const bool solved = curve.segmentCount() > 0;
    out.nodes.clear();
    out.tensions.clear();  // only a Hobby spline has them, and it becomes another kind
    if (target == CurveKind::Bezier) {
        if (solved)
            out.points = bezierPoints(curve, spec.closed);
        out.tangents.clear();
        out.nodes = detectedNodes(out);  // a C1 kind's joints become smooth or symmetric nodes
        return out;
    }
    if (spec.kind == CurveKind::Bezier)
        out.points = anchorsOf(spec);
    if (isGraphKind(target))
        out.closed = false;
    out.tangents.clear();
    if (target == CurveKind::Hermite) {
        // tangents from the curve where it runs through the points, else from the point sequence
        if (solved && isInterpolatingKind(spec.kind) && !isGraphKind(spec.kind))
            out.tangents = curveTangents(curve, out.points.size());
        else if (solved && spec.kind == CurveKind::Bezier) {
            for (std::size_t i = 0; i < out.points.size(); ++i) {
                const int s = static_cast<int>(i);
                out.tangents.push_back(s < curve.segmentCount() ? curve.derivative(s, 0.0)
                                                                : curve.derivative(s - 1, 1.0));
            }
        } else {
            const std::size_t n = out.points.size();
            for (std::size_t i = 0; i < n; ++i) {  // Catmull-Rom tangents of the points
                const Vec3& prev = out.points[i > 0 ? i - 1 : (out.closed ? n - 1 : 0)];
                const Vec3& next = out.points[i + 1 < n ? i + 1 : (out.closed ? 0 : n - 1)];
                out.tangents.push_back(0.5 * (next - prev));
            }
        }
    }
    return out;
}

std::optional<CurveSpec> reversedSpec(const CurveSpec& spec)
{
    if (isGraphKind(spec.kind))
        return std::nullopt;
    CurveSpec out = spec;
    std::reverse(out.points.begin(), out.points.end());
    std::reverse(out.tangents.begin(), out.tangents.end());
    std::reverse(out.nodes.begin(), out.nodes.end());
    std::reverse(out.tensions.begin(), out.tensions.end());
    for (Vec3& m : out.tangents)
        m = -m;
    if (spec.closed && !out.points.empty()) {
        // keep the same starting point: p0 stays first, the rest runs backwards
        std::rotate(out.points.rbegin(), out.points.rbegin() + 1, out.points.rend());
        if (!out.tangents.empty())
            std::rotate(out.tangents.rbegin(), out.tangents.rbegin() + 1, out.tangents.rend());
        if (!out.nodes.empty())
            std::rotate(out.nodes.rbegin(), out.nodes.rbegin() + 1, out.nodes.rend());
        if (!out.tensions.empty())
            std::rotate(out.tensions.rbegin(), out.tensions.rbegin() + 1, out.tensions.rend());
    }
    std::swap(out.start, out.end);
    out.start.derivative = -out.start.derivative;
    out.end.derivative = -out.end.derivative;
    return out;
}

CurveSpec translatedSpec(CurveSpec spec, const Vec3& offset)
{
    const Vec3 move = spec.dimension == 2 ? Vec3(offset.x(), offset.y(), 0.0) : offset;
    for (Vec3& p : spec.points)
        p += move;
    return spec;
}

PointInsertion insertedOnCurve(const CurveSpec& spec, const PiecewiseCurve& curve, int segment, double t)
{
    PointInsertion result{spec, 0};
    const int segments = curve.segmentCount();
    if (segments == 0)
        return result;
    segment = std::clamp(segment, 0, segments - 1);
    t = std::clamp(t, 0.0, 1.0);
    auto& points = result.spec.points;
    const auto n = static_cast<int>(points.size());
    if (spec.kind == CurveKind::Bezier) {
        const auto [left, right] = curve.bezier()[static_cast<std::size_t>(segment)].split(t);
        const int base = 3 * segment;
        points[static_cast<std::size_t>(base + 1)] = left.c1;
        points[static_cast<std::size_t>((base + 2) % n)] = right.c2;
        const Vec3 inserted[3] = {left.c2, left.p3, right.c1};
        points.insert(points.begin() + base + 2, std::begin(inserted), std::end(inserted));
        insertNodes(result.spec, base + 2, 3, {NodeType::Smooth});  // de Casteljau's handles are collinear
        result.index = base + 3;
        return result;
    }
    const Vec3 p = curve.point(segment, t);
    // a B-spline segment i runs closest to points i+1 and i+2: the new point goes between them
    int index = spec.kind == CurveKind::BSpline ? segment + 2 : segment + 1;
    if (spec.closed && index > n)
        index -= n;
    index = std::clamp(index, 0, n);
    points.insert(points.begin() + index, p);
    if (spec.kind == CurveKind::Hermite)  // the curve's tangent there, halved so both new pieces keep a similar speed
        result.spec.tangents.insert(result.spec.tangents.begin() + index, 0.5 * curve.derivative(segment, t));
    if (spec.kind == CurveKind::Hobby && !result.spec.tangents.empty())
        result.spec.tangents.insert(result.spec.tangents.begin() + index, Vec3::Zero());  // free
    if (!result.spec.tensions.empty())
        result.spec.tensions.insert(result.spec.tensions.begin() + index, 1.0);
    result.index = index;
    return result;
}

}  // namespace curves::engine
