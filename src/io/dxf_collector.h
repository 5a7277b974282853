#pragma once
// The first step of reading a DXF: dxflib's callbacks collected into plain shapes (lines, arcs,
// splines, polylines; blocks and their inserts), in the entity's own coordinates, with the
// attributes each needs for its colour, width and name. io/dxf_reader.cpp turns them into curves.

#include "engine/affine_map.h"
#include "engine/elliptic_arc.h"
#include "engine/nurbs.h"

#include <QByteArray>

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace curves::io::dxf {

using engine::Vec3;

struct EntityInfo {
    std::string type;  // "SPLINE"
    std::string layer;
    int color = 256;     // ACI; 256 BYLAYER, 0 BYBLOCK
    int color24 = -1;    // 0xRRGGBB, or -1
    int lineweight = -1; // hundredths of a millimetre; -1 BYLAYER, -2 BYBLOCK, -3 default
    int handle = -1;
};

// An arc with the end points it must have exactly (a bulge's vertices, a circle's start).
struct ArcPart {
    engine::EllipticArc arc;
    Vec3 from, to;
};
using Part = std::variant<engine::CubicBezier, ArcPart>;

struct Shape {
    EntityInfo info;
    std::vector<Part> parts;            // end to end
    std::optional<engine::Nurbs> nurbs; // a SPLINE with control points
    std::vector<Vec3> fitPoints;        // a SPLINE with fit points only
    std::optional<Vec3> startTangent, endTangent;
    bool closed = false;
    std::string problem;  // what is wrong with it (it is left out)
};

struct Insert {
    EntityInfo info;
    std::string block;
    Vec3 at = Vec3::Zero(), scale = Vec3::Ones(), extrusion = Vec3::UnitZ();
    double degrees = 0.0;
    int columns = 1, rows = 1;
    double columnSpacing = 0.0, rowSpacing = 0.0;
};

struct Block {
    Vec3 base = Vec3::Zero();
    std::vector<Shape> shapes;
    std::vector<Insert> inserts;
};

struct Layer {
    int color = 7;
    int color24 = -1;
    int lineweight = -3;
    bool hidden = false;  // off or frozen
    bool locked = false;
};

struct Collected {
    int insUnits = -1;     // $INSUNITS, -1 when not given
    int measurement = -1;  // $MEASUREMENT: 0 imperial, 1 metric
    Block model;           // the ENTITIES section
    std::map<std::string, Block> blocks;
    std::map<std::string, Layer> layers;
    std::map<std::string, int> skipped;  // entity type → count of entities drawing no curve
    std::map<std::string, std::string> firstSkipped;  // entity type → where the first one is
    bool tooMany = false;  // more entities than the limit: stopped collecting
};

// Reads the DXF text (ASCII) with dxflib. Stops collecting after `entityLimit` entities.
[[nodiscard]] Collected collect(const QByteArray& data, qint64 entityLimit);

// The arbitrary axis algorithm (DXF reference, "Object Coordinate Systems"): the map from the
// plane whose normal is an entity's extrusion into the world; the identity for (0, 0, 1).
[[nodiscard]] engine::AffineMap ocsMap(const Vec3& normal);

// "SPLINE (handle 2F) on layer Outline"
[[nodiscard]] std::string describe(const EntityInfo& info);

}  // namespace curves::io::dxf
