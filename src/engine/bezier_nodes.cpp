#include "engine/bezier_nodes.h"

#include <Eigen/Geometry>  // cross

#include <algorithm>
#include <cmath>

namespace curves::engine {

char nodeLetter(NodeType type) noexcept
{
    switch (type) {
    case NodeType::Corner: return 'c';
    case NodeType::Smooth: return 's';
    case NodeType::Symmetric: return 'z';
    }
    return 'c';
}

std::optional<NodeType> nodeFromLetter(char letter) noexcept
{
    switch (letter) {
    case 'c': return NodeType::Corner;
    case 's': return NodeType::Smooth;
    case 'z': return NodeType::Symmetric;
    default: return std::nullopt;
    }
}

AnchorHandles handlesOf(const CurveSpec& spec, int anchor)
{
    const int n = static_cast<int>(spec.points.size());
    if (spec.kind != CurveKind::Bezier || anchor < 0 || anchor >= n || anchor % 3 != 0)
        return {};
    AnchorHandles h;
    if (spec.closed) {
        h.in = (anchor - 1 + n) % n;
        h.out = (anchor + 1) % n;
    } else {
        h.in = anchor > 0 ? anchor - 1 : -1;
        h.out = anchor + 1 < n ? anchor + 1 : -1;
    }
    return h;
}

Vec3 partnerHandle(NodeType type, const Vec3& anchor, const Vec3& moved, const Vec3& other)
{
    const Vec3 arm = moved - anchor;
    const double length = arm.norm();
    if (type == NodeType::Corner || !(length > 0.0))
        return other;
    if (type == NodeType::Symmetric)
        return anchor - arm;
    return anchor - arm / length * (other - anchor).norm();
}

void enforceNodeType(CurveSpec& spec, int anchor, NodeType type)
{
    const AnchorHandles h = handlesOf(spec, anchor);
    if (type == NodeType::Corner || h.in < 0 || h.out < 0)
        return;
    const Vec3 a = spec.points[std::size_t(anchor)];
    Vec3& in = spec.points[std::size_t(h.in)];
    Vec3& out = spec.points[std::size_t(h.out)];
    const double inLength = (in - a).norm(), outLength = (out - a).norm();
    if (!(inLength > 0.0) || !(outLength > 0.0))
        return;
    // the mean of the outgoing direction and the reversed incoming one
    Vec3 direction = (out - a) / outLength - (in - a) / inLength;
    if (!(direction.norm() > 1e-300))
        direction = (out - a) / outLength;  // a cusp: keep the outgoing direction
    direction.normalize();
    const double mean = 0.5 * (inLength + outLength);
    out = a + direction * (type == NodeType::Symmetric ? mean : outLength);
    in = a - direction * (type == NodeType::Symmetric ? mean : inLength);
}

NodeType detectedNodeType(const CurveSpec& spec, int anchor, double angleTolerance, double lengthTolerance)
{
    const AnchorHandles h = handlesOf(spec, anchor);
    if (h.in < 0 || h.out < 0)
        return NodeType::Corner;
    const Vec3 a = spec.points[std::size_t(anchor)];
    const Vec3 in = spec.points[std::size_t(h.in)] - a, out = spec.points[std::size_t(h.out)] - a;
    const double inLength = in.norm(), outLength = out.norm();
    if (!(inLength > 0.0) || !(outLength > 0.0))
        return NodeType::Corner;
    // the angle between `out` and the reversed `in`, by atan2: acos loses small angles to rounding
    if (std::atan2(in.cross(out).norm(), -in.dot(out)) > angleTolerance)
        return NodeType::Corner;
    return std::abs(inLength - outLength) <= lengthTolerance * std::max(inLength, outLength) ? NodeType::Symmetric
                                                                                              : NodeType::Smooth;
}

namespace {

// One spelling for each set of types: no list when every node is a corner.
void dropAllCorners(std::vector<NodeType>& nodes)
{
    if (std::all_of(nodes.begin(), nodes.end(), [](NodeType t) { return t == NodeType::Corner; }))
        nodes.clear();
}

}  // namespace

int anchorOf(const CurveSpec& spec, int point) noexcept
{
    const int n = static_cast<int>(spec.points.size());
    if (point % 3 == 0 || n == 0)
        return point;
    return point % 3 == 1 ? point - 1 : (point + 1) % n;
}

int anchorCount(const CurveSpec& spec) noexcept
{
    return (static_cast<int>(spec.points.size()) + 2) / 3;
}

NodeType nodeTypeAt(const CurveSpec& spec, int anchor) noexcept
{
    if (spec.kind != CurveKind::Bezier || anchor < 0 || anchor % 3 != 0)
        return NodeType::Corner;
    const std::size_t slot = std::size_t(anchor / 3);
    return slot < spec.nodes.size() ? spec.nodes[slot] : NodeType::Corner;
}

void setNodeType(CurveSpec& spec, int anchor, NodeType type)
{
    if (spec.kind != CurveKind::Bezier || anchor < 0 || anchor % 3 != 0 || anchor >= int(spec.points.size()))
        return;
    spec.nodes.resize(std::size_t(anchorCount(spec)), NodeType::Corner);
    spec.nodes[std::size_t(anchor / 3)] = type;
    dropAllCorners(spec.nodes);
}

void fitNodes(CurveSpec& spec)
{
    if (spec.kind != CurveKind::Bezier)
        spec.nodes.clear();
    else if (!spec.nodes.empty())
        spec.nodes.resize(std::size_t(anchorCount(spec)), NodeType::Corner);
    dropAllCorners(spec.nodes);
}

std::vector<NodeType> detectedNodes(const CurveSpec& spec)
{
    std::vector<NodeType> out;
    if (spec.kind != CurveKind::Bezier)
        return out;
    out.reserve(std::size_t(anchorCount(spec)));
    for (int a = 0; a < int(spec.points.size()); a += 3)
        out.push_back(detectedNodeType(spec, a, 1e-7, 1e-7));  // what rounding leaves of exact geometry
    dropAllCorners(out);
    return out;
}

namespace {

// The anchors among points [first, first + count): their slots [begin, end) in the node list.
std::pair<std::size_t, std::size_t> anchorSlots(int first, int count)
{
    const int begin = (std::max(first, 0) + 2) / 3, end = (std::max(first + count, 0) + 2) / 3;
    return {std::size_t(begin), std::size_t(std::max(begin, end))};
}

}  // namespace

void insertNodes(CurveSpec& spec, int first, int count, const std::vector<NodeType>& types)
{
    if (spec.kind != CurveKind::Bezier || (spec.nodes.empty() && types.empty()))
        return;
    const auto [begin, end] = anchorSlots(first, count);
    const std::size_t before = std::size_t(anchorCount(spec)) - (end - begin);  // the anchors there were
    spec.nodes.resize(before, NodeType::Corner);
    std::vector<NodeType> inserted(end - begin, NodeType::Corner);
    std::copy_n(types.begin(), std::min(types.size(), inserted.size()), inserted.begin());
    spec.nodes.insert(spec.nodes.begin() + std::ptrdiff_t(std::min(begin, before)), inserted.begin(), inserted.end());
    dropAllCorners(spec.nodes);
}

std::vector<NodeType> nodesAmong(const CurveSpec& spec, int first, int count)
{
    const auto [begin, end] = anchorSlots(first, count);
    std::vector<NodeType> out;
    if (spec.nodes.empty())
        return out;
    for (std::size_t slot = begin; slot < end; ++slot)
        out.push_back(nodeTypeAt(spec, int(3 * slot)));
    return out;
}

void eraseNodes(CurveSpec& spec, int first, int count)
{
    if (spec.kind != CurveKind::Bezier || spec.nodes.empty())
        return;
    const auto [begin, end] = anchorSlots(first, count);
    const std::size_t from = std::min(begin, spec.nodes.size()), to = std::min(end, spec.nodes.size());
    spec.nodes.erase(spec.nodes.begin() + std::ptrdiff_t(from), spec.nodes.begin() + std::ptrdiff_t(to));
    dropAllCorners(spec.nodes);
}

}  // namespace curves::engine
