#pragma once
// The input of the engine: a plain value describing one curve. Definitions of every field are
// the public contract documented in docs/engine.md.

#include "engine/curve_kind.h"

#include <Eigen/Core>

#include <vector>

namespace curves::engine {

using Vec3 = Eigen::Vector3d;  // 2-D curves keep z = 0

struct EndCondition {
    enum class Type { Natural, Clamped };
    Type type = Type::Natural;
    Vec3 derivative = Vec3::Zero();  // natural kind, clamped: the vector dP/du at the end
    double slope = 0.0;              // function kind, clamped: the slope dy/dx at the end
    double curl = 1.0;               // hobby kind, open: the end's curl (0 straightens it)

    friend bool operator==(const EndCondition&, const EndCondition&) = default;
};

// A Bézier anchor's node type, as vector editors have them (engine/bezier_nodes.h): how its two
// handles move together when one is dragged. Editing semantics only: the curve ignores it.
enum class NodeType : unsigned char { Corner, Smooth, Symmetric };

struct CurveSpec {
    CurveKind kind = CurveKind::Natural;
    bool closed = false;
    int dimension = 2;  // 2 or 3; a 2-D curve has z = 0 everywhere
    Parameterization parameterization = Parameterization::Uniform;
    double tension = 0.0;  // cardinal only, in [-1, 1]
    EndCondition start, end;
    std::vector<Vec3> points;
    std::vector<Vec3> tangents;  // hermite: dP/dt at each point; hobby: a direction, or zero where free (or none)
    std::vector<double> tensions;  // hobby only: one per point (at least 3/4), or none when all are 1
    std::vector<NodeType> nodes;  // bezier only: one per anchor (points 0, 3, ...), or none when all are corners

    friend bool operator==(const CurveSpec&, const CurveSpec&) = default;
};

// Number of segments the spec defines (contract in docs/engine.md); 0 when too few points.
[[nodiscard]] int segmentCountFor(const CurveSpec& spec) noexcept;

}  // namespace curves::engine
