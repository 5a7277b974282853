#pragma once
// Bézier node types, as vector editors have them: at a corner the two handles of an anchor are
// free; at a smooth node they stay on one line through the anchor (a G1 joint), their lengths
// free; at a symmetric node they are also of equal length (C1 in t). Pure geometry on a Bézier
// spec's points (anchor, control, control, anchor, ...); the model stores one type per anchor.

#include "engine/curve_spec.h"

#include <optional>

namespace curves::engine {

enum class NodeType { Corner, Smooth, Symmetric };

// The letters of the file format and of Inkscape's sodipodi:nodetypes: 'c', 's', 'z'.
[[nodiscard]] char nodeLetter(NodeType type) noexcept;
[[nodiscard]] std::optional<NodeType> nodeFromLetter(char letter) noexcept;

// The handles of the anchor at point index `anchor` (a multiple of 3): before and after it, or
// -1 where an open curve ends.
struct AnchorHandles {
    int in = -1, out = -1;
};
[[nodiscard]] AnchorHandles handlesOf(const CurveSpec& spec, int anchor);

// Where the other handle goes when one handle of a node is dragged to `moved`: a corner's stays
// at `other`; a smooth node's turns to the opposite direction keeping its length; a symmetric
// node's mirrors `moved` through the anchor. A handle dragged onto the anchor leaves it.
[[nodiscard]] Vec3 partnerHandle(NodeType type, const Vec3& anchor, const Vec3& moved, const Vec3& other);

// The node's handles made to satisfy `type`: smooth turns both onto the line of their mean
// direction (each keeping its length), symmetric also gives both their mean length. Nothing
// changes at a corner, at an open end, or where a handle lies on its anchor.
void enforceNodeType(CurveSpec& spec, int anchor, NodeType type);

// The type the geometry shows, within `angleTolerance` radians and `lengthTolerance` relative:
// what a file without types, or a conversion to Bézier, starts from.
[[nodiscard]] NodeType detectedNodeType(const CurveSpec& spec, int anchor, double angleTolerance = 1e-9,
                                        double lengthTolerance = 1e-9);

}  // namespace curves::engine
