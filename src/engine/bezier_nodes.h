#pragma once
// Bézier node types, as vector editors have them: at a corner the two handles of an anchor are
// free; at a smooth node they stay on one line through the anchor (a G1 joint), their lengths
// free; at a symmetric node they are also of equal length (C1 in t). Pure geometry on a Bézier
// spec's points (anchor, control, control, anchor, ...); the model stores one type per anchor.

#include "engine/curve_spec.h"

#include <optional>

namespace curves::engine {


// The letters of the file format and of Inkscape's sodipodi:nodetypes: 'c', 's', 'z'.
[[nodiscard]] char nodeLetter(NodeType type) noexcept;
[[nodiscard]] std::optional<NodeType> nodeFromLetter(char letter) noexcept;

// How many anchors a Bézier spec has: one per three points, and the last point of an open curve.
[[nodiscard]] int anchorCount(const CurveSpec& spec) noexcept;
// The type of the anchor at point index `anchor`: a corner where the spec stores none.
[[nodiscard]] NodeType nodeTypeAt(const CurveSpec& spec, int anchor) noexcept;
// Sets the type of the anchor at point index `anchor` (storing corners for the others if the
// spec had no types yet). Nothing for a handle or an index past the end.
void setNodeType(CurveSpec& spec, int anchor, NodeType type);
// The nodes made to fit the points: none for other kinds, and for a Bézier spec whose list has
// the wrong length (after an edit that did not keep them) corners appended or the tail cut.
void fitNodes(CurveSpec& spec);
// The types the geometry shows at every anchor (detectedNodeType): for a curve just made Bézier.
[[nodiscard]] std::vector<NodeType> detectedNodes(const CurveSpec& spec);
// Keeping the types in step when points [first, first + count) are inserted into (after the
// points were) or removed from (before) a Bézier spec: the anchors among them. A Bézier edit
// inserts and removes whole anchor, control, control groups, so the others keep their types.
// `types` are the inserted anchors' (missing ones are corners).
void insertNodes(CurveSpec& spec, int first, int count, const std::vector<NodeType>& types);
[[nodiscard]] std::vector<NodeType> nodesAmong(const CurveSpec& spec, int first, int count);
void eraseNodes(CurveSpec& spec, int first, int count);

// The anchor a Bézier point belongs to: itself, or the anchor a control is the handle of.
[[nodiscard]] int anchorOf(const CurveSpec& spec, int point) noexcept;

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
