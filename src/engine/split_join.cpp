#include "engine/split_join.h"

#include "engine/bezier_nodes.h"
#include "engine/conversion.h"
#include "engine/knots.h"

#include <algorithm>
#include <cmath>
#include <variant>

namespace curves::engine {

namespace {

using Points = std::vector<Vec3>;
using Fidelity = SplitResult::Fidelity;

template <typename T>
std::vector<T> slice(const std::vector<T>& v, int from, int to)  // [from, to]
{
    if (v.empty())
        return {};
    return std::vector<T>(v.begin() + from, v.begin() + to + 1);
}

// [from..n-1] then [0..from]: a closed list opened at `from`, the cut point at both ends.
template <typename T>
std::vector<T> openedAt(const std::vector<T>& v, int from)
{
    if (v.empty())
        return {};
    std::vector<T> out(v.begin() + from, v.end());
    out.insert(out.end(), v.begin(), v.begin() + from + 1);
    return out;
}

CurveSpec part(const CurveSpec& spec, Points points, std::vector<Vec3> tangents)
{
    CurveSpec out = spec;
    out.closed = false;
    out.points = std::move(points);
    out.tangents = std::move(tangents);
    return out;
}

// The blossom of a cubic Bézier piece: de Casteljau with a different parameter at each level.
Vec3 blossom(const CubicBezier& b, double t1, double t2, double t3)
{
    const auto lerp = [](const Vec3& a, const Vec3& c, double t) { return a + t * (c - a); };
    const Vec3 a1 = lerp(b.p0, b.c1, t1), b1 = lerp(b.c1, b.c2, t1), c1 = lerp(b.c2, b.p3, t1);
    const Vec3 a2 = lerp(a1, b1, t2), b2 = lerp(b1, c1, t2);
    return lerp(a2, b2, t3);
}

// dP/du at point `index` of a natural spline: dP/dt of the segment starting there, over its knot
// interval (the segment before it for an open curve's last point).
Vec3 knotDerivative(const CurveSpec& spec, const PiecewiseCurve& curve, int index)
{
    const int n = static_cast<int>(spec.points.size());
    const bool before = index >= curve.segmentCount();
    const int segment = before ? index - 1 : index;
    const double h = knotInterval(spec.points[static_cast<std::size_t>(segment)],
                                  spec.points[static_cast<std::size_t>((segment + 1) % n)], spec.parameterization);
    return curve.derivative(segment, before ? 1.0 : 0.0) / h;
}

// Natural and function parts meet the cut with the curve's own derivative, which makes them exact.
void clampAtCut(const CurveSpec& spec, const PiecewiseCurve& curve, int index, EndCondition& condition)
{
    condition.type = EndCondition::Type::Clamped;
    if (spec.kind == CurveKind::Natural) {
        condition.derivative = knotDerivative(spec, curve, index);
    } else {
        const Vec3 d = curve.derivative(std::min(index, curve.segmentCount() - 1), index >= curve.segmentCount() ? 1.0 : 0.0);
        condition.slope = d.y() / d.x();
    }
}

std::optional<SplitResult> splitBezierAtAnchor(const CurveSpec& spec, int index)
{
    const int n = static_cast<int>(spec.points.size());
    if (index % 3 != 0 || index < 0 || index >= n)
        return std::nullopt;
    CurveSpec typed = spec;
    fitNodes(typed);
    const auto nodes = [](std::vector<NodeType> kept, CurveSpec part) {
        part.nodes = std::move(kept);
        fitNodes(part);
        return part;
    };
    const int slot = index / 3, last = anchorCount(spec) - 1;
    if (spec.closed)
        return SplitResult{{nodes(openedAt(typed.nodes, slot), part(spec, openedAt(spec.points, index), {}))}, Fidelity::Exact};
    if (index == 0 || index == n - 1)
        return std::nullopt;
    return SplitResult{{nodes(slice(typed.nodes, 0, slot), part(spec, slice(spec.points, 0, index), {})),
                        nodes(slice(typed.nodes, slot, last), part(spec, slice(spec.points, index, n - 1), {}))},
                       Fidelity::Exact};
}

std::optional<SplitResult> splitBSplineAtJoint(const CurveSpec& spec, const PiecewiseCurve& curve, int joint)
{
    const int m = curve.segmentCount();
    if (spec.closed)
        return SplitResult{{part(spec, bsplineBetweenJoints(curve, joint, joint + m), {})}, Fidelity::Exact};
    if (joint <= 0 || joint >= m)
        return std::nullopt;
    return SplitResult{{part(spec, bsplineBetweenJoints(curve, 0, joint), {}), part(spec, bsplineBetweenJoints(curve, joint, m), {})},
                       Fidelity::Exact};
}

std::optional<SplitResult> splitInterpolatingAtPoint(const CurveSpec& original, const PiecewiseCurve& curve, int index)
{
    const int n = static_cast<int>(original.points.size());
    CurveSpec spec = original;
    const bool hobby = spec.kind == CurveKind::Hobby;
    if (hobby && index >= 0 && index < curve.segmentCount()) {
        // the cut keeps the curve's direction there: each part then solves the same rows
        spec.tangents.resize(spec.points.size(), Vec3::Zero());
        spec.tangents[std::size_t(index)] = curve.derivative(index, 0.0);
    }
    const bool keepsShape = spec.kind == CurveKind::Hermite || usesEndConditions(spec.kind) || hobby;
    const Fidelity fidelity = keepsShape ? Fidelity::Exact : Fidelity::EndsReshaped;
    if (spec.closed) {
        CurveSpec opened = part(spec, openedAt(spec.points, index), openedAt(spec.tangents, index));
        opened.tensions = openedAt(spec.tensions, index);
        if (spec.kind == CurveKind::Natural) {
            clampAtCut(spec, curve, index, opened.start);
            opened.end = opened.start;
        }
        return SplitResult{{std::move(opened)}, fidelity};
    }
    if (index <= 0 || index >= n - 1)
        return std::nullopt;
    CurveSpec left = part(spec, slice(spec.points, 0, index), slice(spec.tangents, 0, index));
    CurveSpec right = part(spec, slice(spec.points, index, n - 1), slice(spec.tangents, index, n - 1));
    left.tensions = slice(spec.tensions, 0, index);
    right.tensions = slice(spec.tensions, index, n - 1);
    if (usesEndConditions(spec.kind)) {
        clampAtCut(spec, curve, index, left.end);
        right.start = left.end;
    }
    return SplitResult{{std::move(left), std::move(right)}, fidelity};
}

std::optional<CurveSpec> refuse(std::string* why, const char* reason)
{
    if (why)
        *why = reason;
    return std::nullopt;
}

}  // namespace

std::vector<Vec3> bsplineBetweenJoints(const PiecewiseCurve& curve, int from, int to)
{
    const int m = curve.segmentCount();
    if (m == 0 || to <= from)
        return {};
    // the clamped knot vector from, from, from, from, from+1, ..., to-1, to, to, to, to
    std::vector<double> knots(4, from);
    for (int k = from + 1; k < to; ++k)
        knots.push_back(k);
    knots.insert(knots.end(), 4, to);
    const int count = static_cast<int>(knots.size()) - 4;
    std::vector<Vec3> controls;
    controls.reserve(static_cast<std::size_t>(count));
    for (int j = 0; j < count; ++j) {
        // control j is the blossom, at its three knots, of any span it shapes: take one of length 1
        int span = j + 3;
        while (span > j && !(knots[std::size_t(span)] < knots[std::size_t(span) + 1]))
            --span;
        const double a = knots[std::size_t(span)];
        const int segment = ((static_cast<int>(a) % m) + m) % m;
        const CubicBezier& piece = curve.segmentPieces(segment).front();
        controls.push_back(blossom(piece, knots[std::size_t(j) + 1] - a, knots[std::size_t(j) + 2] - a, knots[std::size_t(j) + 3] - a));
    }
    return controls;
}

std::optional<SplitResult> splitAtPoint(const CurveSpec& spec, const PiecewiseCurve& curve, int index)
{
    const int n = static_cast<int>(spec.points.size());
    if (index < 0 || index >= n || curve.segmentCount() == 0)
        return std::nullopt;
    switch (spec.kind) {
    case CurveKind::Bezier: return splitBezierAtAnchor(spec, index);
    case CurveKind::BSpline: {
        // control point j pulls hardest at the start of segment j - 1
        const int m = curve.segmentCount();
        const int joint = spec.closed ? ((index - 1) % m + m) % m : std::clamp(index - 1, 1, m - 1);
        return splitBSplineAtJoint(spec, curve, joint);
    }
    default: return splitInterpolatingAtPoint(spec, curve, index);
    }
}

std::optional<SplitResult> splitAtPlace(const CurveSpec& spec, const PiecewiseCurve& curve, int segment, double t)
{
    const int m = curve.segmentCount();
    if (m == 0 || segment < 0 || segment >= m)
        return std::nullopt;
    constexpr double atJoint = 1e-9;
    const int joint = t <= atJoint ? segment : (t >= 1.0 - atJoint ? segment + 1 : -1);
    if (joint >= 0) {
        const int wrapped = spec.closed ? joint % m : joint;
        if (spec.kind == CurveKind::BSpline)
            return splitBSplineAtJoint(spec, curve, wrapped);
        return splitAtPoint(spec, curve, spec.kind == CurveKind::Bezier ? 3 * wrapped : wrapped);
    }
    if (spec.kind == CurveKind::BSpline) {
        // uniform knots cannot end mid-span: the exact parts are Bézier curves
        const CurveSpec bezier = convertedSpec(spec, curve, CurveKind::Bezier);
        BuildResult built = PiecewiseCurve::build(bezier);
        const auto* asBezier = std::get_if<PiecewiseCurve>(&built);
        if (!asBezier)
            return std::nullopt;
        auto result = splitAtPlace(bezier, *asBezier, segment, t);
        if (result)
            result->fidelity = Fidelity::ExactAsBezier;
        return result;
    }
    const PointInsertion inserted = insertedOnCurve(spec, curve, segment, t);
    BuildResult built = PiecewiseCurve::build(inserted.spec);
    const auto* withPoint = std::get_if<PiecewiseCurve>(&built);
    if (!withPoint)
        return std::nullopt;
    auto result = splitAtPoint(inserted.spec, *withPoint, inserted.index);
    // a new point re-solves every interpolating kind a little (Hermite: the cut segment only)
    if (result && spec.kind != CurveKind::Bezier)
        result->fidelity = Fidelity::EndsReshaped;
    return result;
}

std::optional<CurveSpec> joined(const CurveSpec& first, const CurveSpec& second, std::string* why)
{
    if (first.kind != second.kind)
        return refuse(why, "the curves are of different kinds (convert one first)");
    if (first.closed || second.closed)
        return refuse(why, "a closed curve has no free end (open it first)");
    if (first.points.empty() || second.points.empty())
        return refuse(why, "a curve without points has no end");
    CurveSpec out = first;
    out.dimension = std::max(first.dimension, second.dimension);
    out.end = second.end;
    const Vec3 from = first.points.back(), to = second.points.front();
    const Vec3 meet = 0.5 * (from + to);
    out.points.back() = meet;
    if (first.kind == CurveKind::Bezier) {
        // the handles at the joint keep their offsets from their anchors
        if (out.points.size() >= 2)
            out.points[out.points.size() - 2] += meet - from;
        out.points.insert(out.points.end(), second.points.begin() + 1, second.points.end());
        if (second.points.size() >= 2)
            out.points[first.points.size()] += meet - to;
    } else {
        out.points.insert(out.points.end(), second.points.begin() + 1, second.points.end());
    }
    if (first.kind == CurveKind::Bezier && (!first.nodes.empty() || !second.nodes.empty())) {
        // each keeps its types; the merged anchor's is what its two handles now show
        CurveSpec a = first, b = second;
        fitNodes(a);
        fitNodes(b);
        a.nodes.resize(std::size_t(anchorCount(a)), NodeType::Corner);
        b.nodes.resize(std::size_t(anchorCount(b)), NodeType::Corner);
        out.nodes = a.nodes;
        out.nodes.insert(out.nodes.end(), b.nodes.begin() + 1, b.nodes.end());
        if (!out.nodes.empty())
            out.nodes[a.nodes.size() - 1] = detectedNodeType(out, 3 * (int(a.nodes.size()) - 1), 1e-7, 1e-7);
        fitNodes(out);
    }
    if (first.kind == CurveKind::Hermite && !first.tangents.empty() && !second.tangents.empty()) {
        out.tangents.back() = 0.5 * (first.tangents.back() + second.tangents.front());
        out.tangents.insert(out.tangents.end(), second.tangents.begin() + 1, second.tangents.end());
    }
    if (first.kind == CurveKind::Hobby) {
        // the joint is free (its two ends' directions would differ); the rest keep theirs
        const auto perPoint = [](const auto& a, const auto& b, std::size_t na, std::size_t nb, auto fill) {
            using T = typename std::decay_t<decltype(a)>::value_type;
            std::vector<T> joint = a.empty() ? std::vector<T>(na, fill) : a;
            const std::vector<T> tail = b.empty() ? std::vector<T>(nb, fill) : b;
            joint.insert(joint.end(), tail.begin() + 1, tail.end());
            return joint;
        };
        const std::size_t na = first.points.size(), nb = second.points.size();
        if (!first.tangents.empty() || !second.tangents.empty()) {
            out.tangents = perPoint(first.tangents, second.tangents, na, nb, Vec3::Zero());
            out.tangents[na - 1] = Vec3::Zero();
        }
        if (!first.tensions.empty() || !second.tensions.empty()) {
            out.tensions = perPoint(first.tensions, second.tensions, na, nb, 1.0);
            out.tensions[na - 1] = 0.5 * (out.tensions[na - 1] + (second.tensions.empty() ? 1.0 : second.tensions.front()));
        }
    }
    return out;
}

}  // namespace curves::engine
