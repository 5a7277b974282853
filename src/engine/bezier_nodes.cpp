#include "engine/bezier_nodes.h"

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
    const double cosine = std::clamp(-in.dot(out) / (inLength * outLength), -1.0, 1.0);
    if (std::acos(cosine) > angleTolerance)
        return NodeType::Corner;
    return std::abs(inLength - outLength) <= lengthTolerance * std::max(inLength, outLength) ? NodeType::Symmetric
                                                                                              : NodeType::Smooth;
}

}  // namespace curves::engine
