#include "io/dxf_collector.h"

#include <dl_creationadapter.h>
#include <dl_dxf.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <numbers>
#include <sstream>
#include <string>
#include <string_view>

namespace curves::io::dxf {

namespace {

engine::CubicBezier straight(const Vec3& a, const Vec3& b)
{
    return {a, a + (b - a) / 3.0, a + 2.0 * (b - a) / 3.0, b};
}

// From `from` to `to` along a bulge (tan of a quarter of the arc's angle, positive counter-
// clockwise), in the plane z = from.z of the OCS.
Part bulgeSegment(const Vec3& from, const Vec3& to, double bulge)
{
    const Vec3 chord = to - from;
    const double d = std::hypot(chord.x(), chord.y());
    if (bulge == 0.0 || d == 0.0 || !std::isfinite(bulge))
        return straight(from, to);
    const double sagitta = bulge * d / 2.0, radius = d / 2.0 * (1.0 + bulge * bulge) / (2.0 * bulge);  // both signed
    const Vec3 left(-chord.y() / d, chord.x() / d, 0.0);
    const Vec3 centre = (from + to) / 2.0 + left * (radius - sagitta);
    const double r = std::abs(radius);
    const double start = std::atan2(from.y() - centre.y(), from.x() - centre.x());
    return ArcPart{{Vec3(centre.x(), centre.y(), from.z()), Vec3(r, 0, 0), Vec3(0, r, 0), start, 4.0 * std::atan(bulge)}, from, to};
}

void mapPart(const engine::AffineMap& ocs, Part& part)
{
    if (auto* z = std::get_if<engine::CubicBezier>(&part)) {
        *z = {ocs(z->p0), ocs(z->c1), ocs(z->c2), ocs(z->p3)};
        return;
    }
    auto& a = std::get<ArcPart>(part);
    a.arc.centre = ocs(a.arc.centre);
    a.arc.u = ocs.linear * a.arc.u;
    a.arc.v = ocs.linear * a.arc.v;
    a.from = ocs(a.from);
    a.to = ocs(a.to);
}

double radians(double degrees)
{
    return degrees * std::numbers::pi / 180.0;
}

// A sweep from a start to an end angle counter-clockwise, in (0, full].
double sweepBetween(double start, double end, double full)
{
    double sweep = std::fmod(end - start, full);
    if (!(sweep > 0))
        sweep += full;
    return sweep;
}

class Collector final : public DL_CreationAdapter {
public:
    explicit Collector(qint64 entityLimit) : m_limit(entityLimit) {}

    Collected take()
    {
        flush();
        return std::move(m_out);
    }

    void setVariableInt(const std::string& key, int value, int) override
    {
        if (key == "$INSUNITS")
            m_out.insUnits = value;
        else if (key == "$MEASUREMENT")
            m_out.measurement = value;
    }

    void addLayer(const DL_LayerData& data) override
    {
        const DL_Attributes a = getAttributes();
        Layer& layer = m_out.layers[data.name];
        layer.color = std::abs(a.getColor());
        layer.color24 = a.getColor24();
        layer.lineweight = a.getWidth();
        layer.hidden = data.off || a.getColor() < 0 || (data.flags & 1) != 0;  // off, or frozen
        layer.locked = (data.flags & 4) != 0;
    }

    void addBlock(const DL_BlockData& data) override
    {
        flush();
        m_blockName = data.name;
        Block& b = m_out.blocks[data.name];
        b.base = Vec3(data.bpx, data.bpy, data.bpz);
    }
    void endBlock() override
    {
        flush();
        m_blockName.reset();
    }

    void addLine(const DL_LineData& d) override
    {
        if (Shape* s = begin("LINE"))
            s->parts.push_back(straight(Vec3(d.x1, d.y1, d.z1), Vec3(d.x2, d.y2, d.z2)));
    }

    void addArc(const DL_ArcData& d) override
    {
        Shape* s = begin("ARC");
        if (!s)
            return;
        const double start = radians(d.angle1), sweep = sweepBetween(radians(d.angle1), radians(d.angle2), 2.0 * std::numbers::pi);
        engine::EllipticArc arc{Vec3(d.cx, d.cy, d.cz), Vec3(d.radius, 0, 0), Vec3(0, d.radius, 0), start, sweep};
        s->parts.push_back(ArcPart{arc, arc.point(start), arc.point(start + sweep)});
        placeInOcs(*s);
    }

    void addCircle(const DL_CircleData& d) override
    {
        Shape* s = begin("CIRCLE");
        if (!s)
            return;
        const engine::EllipticArc arc{Vec3(d.cx, d.cy, d.cz), Vec3(d.radius, 0, 0), Vec3(0, d.radius, 0), 0.0, 2.0 * std::numbers::pi};
        s->parts.push_back(ArcPart{arc, arc.point(0), arc.point(0)});
        s->closed = true;
        placeInOcs(*s);
    }

    void addEllipse(const DL_EllipseData& d) override
    {
        Shape* s = begin("ELLIPSE");
        if (!s)
            return;
        const Vec3 major(d.mx, d.my, d.mz), normal = extrusion();
        const double full = 2.0 * std::numbers::pi;
        const double sweep = std::abs(d.angle2 - d.angle1 - full) < 1e-12 ? full : sweepBetween(d.angle1, d.angle2, full);
        const engine::EllipticArc arc{Vec3(d.cx, d.cy, d.cz), major, d.ratio * normal.normalized().cross(major), d.angle1, sweep};
        s->parts.push_back(ArcPart{arc, arc.point(d.angle1), sweep == full ? arc.point(d.angle1) : arc.point(d.angle1 + sweep)});
        s->closed = sweep == full;
    }

    void addPolyline(const DL_PolylineData& d) override
    {
        Shape* s = begin(d.flags & 8 ? "POLYLINE" : "LWPOLYLINE");
        if (!s)
            return;
        m_polyline = true;
        m_polylineClosed = (d.flags & 1) != 0;
        m_polyline3d = (d.flags & 8) != 0;
        m_elevation = d.elevation;
        m_vertices.clear();
        if (d.flags & (16 | 64))
            s->problem = "polygon meshes and polyface meshes are not curves";
    }
    void addVertex(const DL_VertexData& d) override
    {
        if (m_polyline)
            m_vertices.push_back({Vec3(d.x, d.y, m_polyline3d ? d.z : (d.z != 0.0 ? d.z : m_elevation)), d.bulge});
    }
    void endSequence() override { flush(); }

    void addSpline(const DL_SplineData& d) override
    {
        Shape* s = begin("SPLINE");
        if (!s)
            return;
        m_spline = true;
        m_splineDegree = int(d.degree);
        m_splineFlags = d.flags;
        m_knots.clear();
        m_controls.clear();
        m_weights.clear();
        s->fitPoints.clear();
        const Vec3 t0(d.tangentStartX, d.tangentStartY, d.tangentStartZ), t1(d.tangentEndX, d.tangentEndY, d.tangentEndZ);
        if (t0.allFinite() && t0.norm() > 0)
            s->startTangent = t0;
        if (t1.allFinite() && t1.norm() > 0)
            s->endTangent = t1;
    }
    void addKnot(const DL_KnotData& d) override
    {
        if (m_spline)
            m_knots.push_back(d.k);
    }
    void addControlPoint(const DL_ControlPointData& d) override
    {
        if (m_spline) {
            m_controls.emplace_back(d.x, d.y, d.z);
            m_weights.push_back(d.w);
        }
    }
    void addFitPoint(const DL_FitPointData& d) override
    {
        if (m_spline && m_current)
            m_current->fitPoints.emplace_back(d.x, d.y, d.z);
    }

    void addInsert(const DL_InsertData& d) override
    {
        flush();
        if (!count())
            return;
        Insert insert;
        insert.info = info("INSERT");
        insert.block = d.name;
        insert.at = Vec3(d.ipx, d.ipy, d.ipz);
        insert.scale = Vec3(d.sx, d.sy, d.sz);
        insert.extrusion = extrusion();
        insert.degrees = d.angle;
        insert.columns = std::max(1, d.cols);
        insert.rows = std::max(1, d.rows);
        insert.columnSpacing = d.colSp;
        insert.rowSpacing = d.rowSp;
        target().inserts.push_back(std::move(insert));
    }

    // Entities that draw no curve: counted by type for the report.
    void addPoint(const DL_PointData&) override { skip("POINT"); }
    void addXLine(const DL_XLineData&) override { skip("XLINE"); }
    void addRay(const DL_RayData&) override { skip("RAY"); }
    void addTrace(const DL_TraceData&) override { skip("TRACE"); }
    void add3dFace(const DL_3dFaceData&) override { skip("3DFACE"); }
    void addSolid(const DL_SolidData&) override { skip("SOLID"); }
    void addMText(const DL_MTextData&) override { skip("MTEXT"); }
    void addText(const DL_TextData&) override { skip("TEXT"); }
    void addArcAlignedText(const DL_ArcAlignedTextData&) override { skip("ARCALIGNEDTEXT"); }
    void addAttribute(const DL_AttributeData&) override { skip("ATTRIB"); }
    void addDimAlign(const DL_DimensionData&, const DL_DimAlignedData&) override { skip("DIMENSION"); }
    void addDimLinear(const DL_DimensionData&, const DL_DimLinearData&) override { skip("DIMENSION"); }
    void addDimRadial(const DL_DimensionData&, const DL_DimRadialData&) override { skip("DIMENSION"); }
    void addDimDiametric(const DL_DimensionData&, const DL_DimDiametricData&) override { skip("DIMENSION"); }
    void addDimAngular(const DL_DimensionData&, const DL_DimAngular2LData&) override { skip("DIMENSION"); }
    void addDimAngular3P(const DL_DimensionData&, const DL_DimAngular3PData&) override { skip("DIMENSION"); }
    void addDimOrdinate(const DL_DimensionData&, const DL_DimOrdinateData&) override { skip("DIMENSION"); }
    void addLeader(const DL_LeaderData&) override { skip("LEADER"); }
    void addHatch(const DL_HatchData&) override { skip("HATCH"); }
    void addImage(const DL_ImageData&) override { skip("IMAGE"); }

private:
    struct Vertex {
        Vec3 point;
        double bulge;
    };

    Block& target() { return m_blockName ? m_out.blocks[*m_blockName] : m_out.model; }

    bool count()
    {
        if (++m_entities > m_limit) {
            m_out.tooMany = true;
            return false;
        }
        return true;
    }

    EntityInfo info(const char* type)
    {
        const DL_Attributes a = getAttributes();
        return {type, a.getLayer(), a.getColor(), a.getColor24(), a.getWidth(), a.getHandle()};
    }

    Vec3 extrusion()
    {
        const double* d = getExtrusion()->getDirection();
        return d ? Vec3(d[0], d[1], d[2]) : Vec3::UnitZ();
    }

    // A new shape for an entity (the one before it finished), or none over the limit or in paper space.
    Shape* begin(const char* type)
    {
        flush();
        if (getAttributes().isInPaperSpace()) {
            skip("paper space entity");
            return nullptr;
        }
        if (!count())
            return nullptr;
        m_shape = Shape();
        m_shape.info = info(type);
        m_current = &m_shape;
        m_ocs = ocsMap(extrusion());
        return m_current;
    }

    void placeInOcs(Shape& s)
    {
        for (Part& p : s.parts)
            mapPart(m_ocs, p);
    }

    void skip(const char* type)
    {
        flush();
        if (m_out.skipped[type]++ == 0)
            m_out.firstSkipped[type] = describe(info(type));
    }

    // Finishes the polyline or spline whose vertices, knots and points have been arriving.
    void flush()
    {
        if (!m_current)
            return;
        Shape& s = *m_current;
        if (m_polyline)
            finishPolyline(s);
        if (m_spline)
            finishSpline(s);
        target().shapes.push_back(std::move(s));
        m_current = nullptr;
        m_polyline = m_spline = false;
    }

    void finishPolyline(Shape& s)
    {
        if (!s.problem.empty())
            return;
        if (m_vertices.size() < 2) {
            s.problem = "a polyline of " + std::to_string(m_vertices.size()) + " vertex draws nothing";
            return;
        }
        const std::size_t n = m_vertices.size();
        for (std::size_t i = 0; i + 1 < n; ++i)
            s.parts.push_back(m_polyline3d ? Part(straight(m_vertices[i].point, m_vertices[i + 1].point))
                                           : bulgeSegment(m_vertices[i].point, m_vertices[i + 1].point, m_vertices[i].bulge));
        if (m_polylineClosed && m_vertices.back().point != m_vertices.front().point)
            s.parts.push_back(m_polyline3d ? Part(straight(m_vertices.back().point, m_vertices.front().point))
                                           : bulgeSegment(m_vertices.back().point, m_vertices.front().point, m_vertices.back().bulge));
        s.closed = m_polylineClosed;
        if (!m_polyline3d)
            placeInOcs(s);
    }

    void finishSpline(Shape& s)
    {
        s.closed = (m_splineFlags & (1 | 2)) != 0;
        if (m_controls.empty()) {
            if (s.fitPoints.size() < 2)
                s.problem = "a spline with neither control points nor two fit points";
            return;
        }
        engine::Nurbs n;
        n.degree = m_splineDegree;
        n.knots = std::move(m_knots);
        n.points = std::move(m_controls);
        n.weights = std::move(m_weights);
        if (std::all_of(n.weights.begin(), n.weights.end(), [](double w) { return w == 1.0; }))
            n.weights.clear();
        if (const auto problem = engine::nurbsProblem(n))
            s.problem = *problem;
        else
            s.nurbs = std::move(n);
        s.fitPoints.clear();  // the control points define the curve
    }

    Collected m_out;
    qint64 m_limit;
    qint64 m_entities = 0;
    std::optional<std::string> m_blockName;
    Shape m_shape;
    Shape* m_current = nullptr;
    engine::AffineMap m_ocs;
    bool m_polyline = false, m_polylineClosed = false, m_polyline3d = false;
    double m_elevation = 0.0;
    std::vector<Vertex> m_vertices;
    bool m_spline = false;
    int m_splineDegree = 3, m_splineFlags = 0;
    std::vector<double> m_knots, m_weights;
    std::vector<Vec3> m_controls;
};

}  // namespace

engine::AffineMap ocsMap(const Vec3& normal)
{
    engine::AffineMap m;
    const double length = normal.norm();
    if (!(length > 0) || !std::isfinite(length) || normal == Vec3::UnitZ())
        return m;
    const Vec3 z = normal / length;
    const Vec3 x = (std::abs(z.x()) < 1.0 / 64 && std::abs(z.y()) < 1.0 / 64 ? Vec3::UnitY().cross(z) : Vec3::UnitZ().cross(z)).normalized();
    m.linear.col(0) = x;
    m.linear.col(1) = z.cross(x).normalized();
    m.linear.col(2) = z;
    return m;
}

std::string describe(const EntityInfo& info)
{
    std::ostringstream s;
    s << info.type;
    if (info.handle >= 0)
        s << " (handle " << std::hex << std::uppercase << info.handle << ")";
    if (!info.layer.empty())
        s << " on layer " << info.layer;
    return s.str();
}

namespace {

std::string_view trimmed(std::string_view v)
{
    while (!v.empty() && (v.front() == ' ' || v.front() == '\t'))
        v.remove_prefix(1);
    while (!v.empty() && (v.back() == ' ' || v.back() == '\t' || v.back() == '\r'))
        v.remove_suffix(1);
    return v;
}

// dxflib allocates the arrays some groups declare before any item arrives (a SPLINE's knots,
// control and fit points, 72 to 74; an LWPOLYLINE's vertices, 90; a LEADER's, 76): a file of a
// few bytes could ask for gigabytes (found by fuzz_dxf_reader). No file holds more items than
// it has lines, so a larger count is lowered to that, in place (right-aligned in its line).
void boundDeclaredCounts(std::string& text)
{
    const long long most = static_cast<long long>(text.size() / 4 + 1);
    std::string entity;
    std::size_t at = 0;
    while (at < text.size()) {
        const std::size_t codeEnd = text.find('\n', at);
        if (codeEnd == std::string::npos)
            return;
        const std::size_t valueBegin = codeEnd + 1;
        const std::size_t valueEnd = std::min(text.find('\n', valueBegin), text.size());
        const std::string_view code = trimmed(std::string_view(text).substr(at, codeEnd - at));
        std::string_view value = std::string_view(text).substr(valueBegin, valueEnd - valueBegin);
        at = valueEnd + 1;
        if (code == "0") {
            entity = trimmed(value);
            continue;
        }
        const bool declares = (entity == "SPLINE" && (code == "72" || code == "73" || code == "74")) ||
                              (entity == "LWPOLYLINE" && code == "90") || (entity == "LEADER" && code == "76");
        if (!declares)
            continue;
        if (!value.empty() && value.back() == '\r')
            value.remove_suffix(1);
        const std::string digits(trimmed(value));
        if (std::strtoll(digits.c_str(), nullptr, 10) <= most)
            continue;
        const std::string bound = std::to_string(most);  // no longer than the larger number it replaces
        if (bound.size() > value.size())
            continue;
        text.replace(valueBegin, value.size(), std::string(value.size() - bound.size(), ' ') + bound);
    }
}

}  // namespace

Collected collect(const QByteArray& data, qint64 entityLimit)
{
    Collector collector(entityLimit);
    std::string text = data.toStdString();
    boundDeclaredCounts(text);
    std::istringstream stream(std::move(text));
    DL_Dxf dxf;
    dxf.in(stream, &collector);
    return collector.take();
}

}  // namespace curves::io::dxf
