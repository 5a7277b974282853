#include "io/dxf_reader.h"

#include "engine/affine_map.h"
#include "engine/bezier_nodes.h"
#include "io/dxf_collector.h"
#include "io/project_reader.h"

#include <QCoreApplication>
#include <QFileInfo>
#include <QHash>
#include <QRegularExpression>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <numbers>

namespace curves::io {

namespace {

using dxf::Vec3;
using engine::AffineMap;

QString tr(const char* text)
{
    return QCoreApplication::translate("DxfReader", text);
}

constexpr int maxInsertDepth = 16;

QString text(const std::string& s)
{
    return QString::fromStdString(s);
}

// Millimetres per drawing unit of $INSUNITS, and the document units it is nearest to.
struct FileUnits {
    double millimetres = 1.0;
    model::Units units = model::Units::Millimetres;
    bool known = true;
};

FileUnits fileUnits(int insUnits, int measurement)
{
    using U = model::Units;
    switch (insUnits) {
    case 1: return {25.4, U::Inches};
    case 2: return {304.8, U::Inches};      // feet
    case 3: return {1609344.0, U::Inches};  // miles
    case 4: return {1.0, U::Millimetres};
    case 5: return {10.0, U::Millimetres};
    case 6: return {1000.0, U::Millimetres};
    case 7: return {1e6, U::Millimetres};
    case 8: return {25.4e-6, U::Inches};  // microinches
    case 9: return {0.0254, U::Inches};   // mils
    case 10: return {914.4, U::Inches};   // yards
    case 13: return {1e-3, U::Millimetres};
    case 14: return {100.0, U::Millimetres};
    case 0:
    case -1: return measurement == 0 ? FileUnits{25.4, U::Inches} : FileUnits{1.0, U::Millimetres};  // unitless: as $MEASUREMENT says
    default: return {1.0, U::Millimetres, false};
    }
}

// Document units per drawing unit: exactly 1 for the same unit, 12 for feet into inches.
double unitFactor(const FileUnits& from, int insUnits, model::Units to)
{
    const double target = model::millimetresPerUnit(to);
    if (from.millimetres == target || (insUnits == 1 && to == model::Units::Inches) || (insUnits == 4 && to == model::Units::Millimetres))
        return 1.0;
    if (insUnits == 2 && to == model::Units::Inches)
        return 12.0;
    if (insUnits == 5 && to == model::Units::Millimetres)
        return 10.0;
    if (insUnits == 6 && to == model::Units::Millimetres)
        return 1000.0;
    return from.millimetres / target;
}

// What an entity in a block takes from the insert that places it.
struct Inherited {
    std::string layer;   // for entities on layer 0
    QColor color;        // for BYBLOCK
    int lineweight = -3; // for BYBLOCK
};

struct Placed {
    dxf::Shape shape;
    Inherited from;
    bool inBlock = false;
};

void mapShape(dxf::Shape& s, const AffineMap& m)
{
    for (dxf::Part& part : s.parts) {
        if (auto* z = std::get_if<engine::CubicBezier>(&part)) {
            *z = {m(z->p0), m(z->c1), m(z->c2), m(z->p3)};
        } else {
            auto& a = std::get<dxf::ArcPart>(part);
            a.arc.centre = m(a.arc.centre);
            a.arc.u = m.linear * a.arc.u;
            a.arc.v = m.linear * a.arc.v;
            a.from = m(a.from);
            a.to = m(a.to);
        }
    }
    if (s.nurbs)
        for (Vec3& p : s.nurbs->points)
            p = m(p);
    for (Vec3& p : s.fitPoints)
        p = m(p);
    if (s.startTangent)
        s.startTangent = m.linear * *s.startTangent;
    if (s.endTangent)
        s.endTangent = m.linear * *s.endTangent;
}

class Converter {
public:
    Converter(dxf::Collected collected, const DxfReadOptions& options, const QString& source)
        : m_in(std::move(collected)), m_options(options), m_source(source)
    {
    }

    std::variant<ImportedDrawing, Error> run()
    {
        const FileUnits units = fileUnits(m_in.insUnits, m_in.measurement);
        if (!units.known)
            m_out.notes.push_back({ImportNote::Kind::Skipped, tr("header"),
                                   tr("$INSUNITS %1 is not a unit the importer knows; millimetres are assumed").arg(m_in.insUnits)});
        m_out.units = m_options.units.value_or(units.units);
        m_factor = unitFactor(units, m_in.insUnits, m_out.units);
        try {
            place(m_in.model, AffineMap(), true, Inherited(), false, 0);
            m_tolerance = 1e-9 * extent();
            for (Placed& p : m_placed)
                convert(p);
        } catch (const Error& e) {
            return e;
        }
        joinChains();
        for (model::CurveData& c : m_out.curves)
            c.name = numbered(c.name);
        report();
        if (auto e = keepWithinProjectLimits(m_out, m_source))
            return *e;
        return std::move(m_out);
    }

private:
    void place(const dxf::Block& block, const AffineMap& map, bool identity, const Inherited& from, bool inBlock, int depth)
    {
        for (const dxf::Shape& shape : block.shapes) {
            if (qint64(m_placed.size()) >= m_options.entityLimit)
                throw Error{m_source, {}, tr("the file draws more than %1 entities (counting each insert of a block)").arg(m_options.entityLimit)};
            Placed p{shape, from, inBlock};
            if (!identity)
                mapShape(p.shape, map);
            m_placed.push_back(std::move(p));
        }
        for (const dxf::Insert& insert : block.inserts) {
            const auto found = m_in.blocks.find(insert.block);
            const QString where = text(dxf::describe(insert.info));
            if (found == m_in.blocks.end()) {
                m_out.notes.push_back({ImportNote::Kind::Error, where, tr("the block \"%1\" is not in the file").arg(text(insert.block))});
                continue;
            }
            if (depth >= maxInsertDepth || std::find(m_active.begin(), m_active.end(), insert.block) != m_active.end()) {
                m_out.notes.push_back({ImportNote::Kind::Error, where,
                                       tr("the block \"%1\" inserts itself (or blocks nest deeper than %2)").arg(text(insert.block)).arg(maxInsertDepth)});
                continue;
            }
            const qint64 copies = qint64(insert.columns) * insert.rows;
            if (copies > 100'000) {
                m_out.notes.push_back({ImportNote::Kind::Error, where, tr("an array of %1 copies is more than the 100,000 allowed").arg(copies)});
                continue;
            }
            Inherited inherited;
            inherited.layer = insert.info.layer == "0" && inBlock ? from.layer : insert.info.layer;
            inherited.color = resolvedColor(insert.info, from);
            inherited.lineweight = resolvedLineweight(insert.info, from);
            const AffineMap scale = engine::scaling(insert.scale, Vec3::Zero()).after(engine::translation(-found->second.base));
            const AffineMap turn = engine::rotation(insert.degrees * std::numbers::pi / 180.0, Vec3::Zero());
            m_active.push_back(insert.block);
            for (int row = 0; row < insert.rows; ++row)
                for (int column = 0; column < insert.columns; ++column) {
                    const AffineMap cell = engine::translation(Vec3(column * insert.columnSpacing, row * insert.rowSpacing, 0)).after(scale);
                    const AffineMap local = dxf::ocsMap(insert.extrusion).after(engine::translation(insert.at).after(turn.after(cell)));
                    place(found->second, map.after(local), false, inherited, true, depth + 1);
                }
            m_active.pop_back();
        }
    }

    const dxf::Layer* layerOf(const std::string& name) const
    {
        const auto found = m_in.layers.find(name);
        return found == m_in.layers.end() ? nullptr : &found->second;
    }

    QColor resolvedColor(const dxf::EntityInfo& info, const Inherited& from) const
    {
        if (info.color24 >= 0)
            return QColor(QRgb(unsigned(info.color24) & 0xffffffu));
        if (info.color == 0)
            return from.color.isValid() ? from.color : QColor(Qt::black);  // BYBLOCK
        if (info.color >= 1 && info.color <= 255)
            return aciColor(info.color);
        const dxf::Layer* layer = layerOf(info.layer == "0" && !from.layer.empty() ? from.layer : info.layer);
        if (!layer)
            return QColor(Qt::black);
        return layer->color24 >= 0 ? QColor(QRgb(unsigned(layer->color24) & 0xffffffu)) : aciColor(layer->color);
    }

    int resolvedLineweight(const dxf::EntityInfo& info, const Inherited& from) const
    {
        if (info.lineweight == -2)
            return from.lineweight;
        if (info.lineweight == -1) {
            const dxf::Layer* layer = layerOf(info.layer == "0" && !from.layer.empty() ? from.layer : info.layer);
            return layer ? layer->lineweight : -3;
        }
        return info.lineweight;
    }

    // The diagonal of the box around every defining point, for the approximations' tolerance.
    double extent() const
    {
        Eigen::AlignedBox3d box;
        const auto add = [&](const Vec3& p) {
            if (p.allFinite())
                box.extend(p);
        };
        for (const Placed& p : m_placed) {
            for (const dxf::Part& part : p.shape.parts) {
                if (const auto* z = std::get_if<engine::CubicBezier>(&part)) {
                    add(z->p0);
                    add(z->p3);
                } else {
                    const auto& a = std::get<dxf::ArcPart>(part).arc;
                    add(a.centre + a.u + a.v);
                    add(a.centre - a.u - a.v);
                }
            }
            if (p.shape.nurbs)
                for (const Vec3& q : p.shape.nurbs->points)
                    add(q);
            for (const Vec3& q : p.shape.fitPoints)
                add(q);
        }
        const double diagonal = box.isEmpty() ? 0.0 : box.diagonal().norm();
        return diagonal > 0 && std::isfinite(diagonal) ? diagonal : 1.0;
    }

    static QString curveName(const std::string& layerName)
    {
        QString name = text(layerName);
        static const QRegularExpression ours(QStringLiteral("^C\\d+-(.+)$"));  // as our DXF export names layers
        if (const auto match = ours.match(name); match.hasMatch())
            name = match.captured(1);
        return name;
    }
    QString numbered(const QString& name)
    {
        const int n = ++m_perLayer[name];
        return n == 1 ? name : QStringLiteral("%1 %2").arg(name).arg(n);
    }

    // Entities that follow one another on a layer, each starting exactly where the one before ends
    // (a curve written one SPLINE per piece, a profile of lines and arcs), become one curve.
    void joinChains()
    {
        std::vector<model::CurveData> joined;
        bool grown = false;
        for (model::CurveData& c : m_out.curves) {
            model::CurveData* last = joined.empty() ? nullptr : &joined.back();
            const bool chains = last && last->name == c.name && last->style == c.style && last->visible == c.visible &&
                                last->locked == c.locked && last->spec.kind == engine::CurveKind::Bezier &&
                                c.spec.kind == engine::CurveKind::Bezier && !last->spec.closed && !c.spec.closed &&
                                last->spec.points.back() == c.spec.points.front();
            if (!chains) {
                if (grown)
                    finishChain(joined.back());
                grown = false;
                joined.push_back(std::move(c));
                continue;
            }
            last->spec.points.insert(last->spec.points.end(), c.spec.points.begin() + 1, c.spec.points.end());
            last->spec.dimension = std::max(last->spec.dimension, c.spec.dimension);
            grown = true;
        }
        if (grown)
            finishChain(joined.back());
        m_out.curves = std::move(joined);
    }
    static void finishChain(model::CurveData& c)
    {
        std::vector<Vec3>& p = c.spec.points;
        if (p.size() >= 7 && p.back() == p.front()) {
            p.pop_back();
            c.spec.closed = true;
        }
        c.spec.nodes = engine::detectedNodes(c.spec);
        if (std::all_of(c.spec.nodes.begin(), c.spec.nodes.end(), [](engine::NodeType t) { return t == engine::NodeType::Corner; }))
            c.spec.nodes.clear();
    }

    void convert(Placed& placed)
    {
        dxf::Shape& s = placed.shape;
        const QString where = text(dxf::describe(s.info));
        if (!s.problem.empty()) {
            m_out.notes.push_back({ImportNote::Kind::Error, where, text(s.problem) + tr("; it is left out")});
            return;
        }
        model::CurveData c;
        const std::string layer = s.info.layer == "0" && placed.inBlock && !placed.from.layer.empty() ? placed.from.layer : s.info.layer;
        c.name = curveName(layer);
        c.style.color = resolvedColor(s.info, placed.from);
        const int lineweight = resolvedLineweight(s.info, placed.from);
        c.style.width = (lineweight > 0 ? lineweight / 100.0 : 0.25) / model::millimetresPerUnit(m_out.units);
        if (const dxf::Layer* l = layerOf(layer)) {
            c.visible = !l->hidden;
            c.locked = l->locked;
        }
        if (!s.fitPoints.empty())
            c.spec.points = s.fitPoints;
        else if (!bezier(s, c.spec, where))
            return;
        for (Vec3& p : c.spec.points) {
            if (m_factor != 1.0)
                p *= m_factor;
            if (!p.allFinite() || p.cwiseAbs().maxCoeff() > maxCoordinate) {
                m_out.notes.push_back({ImportNote::Kind::Error, where, tr("coordinates beyond ±1e12 in the drawing's units; it is left out")});
                return;
            }
        }
        // in the drawing's units, where scaling may have made neighbours equal
        if (!s.fitPoints.empty() && !fitSpline(s, c.spec, where))
            return;
        c.spec.dimension = std::any_of(c.spec.points.begin(), c.spec.points.end(), [](const Vec3& p) { return p.z() != 0.0; }) ? 3 : 2;
        if (c.spec.kind == engine::CurveKind::Bezier) {
            c.spec.nodes = engine::detectedNodes(c.spec);
            if (std::all_of(c.spec.nodes.begin(), c.spec.nodes.end(), [](engine::NodeType t) { return t == engine::NodeType::Corner; }))
                c.spec.nodes.clear();
        }
        m_out.pointCount += qint64(c.spec.points.size());
        if (m_out.pointCount > m_options.pointLimit)
            throwLimit(where);
        m_out.curves.push_back(std::move(c));
    }

    [[noreturn]] void throwLimit(const QString& where) const
    {
        throw Error{m_source, where, tr("more than the limit of %L1 points").arg(m_options.pointLimit)};
    }

    // Lines, arcs and splines as one Bézier chain; false (with a note) when it draws nothing.
    bool bezier(const dxf::Shape& s, engine::CurveSpec& spec, const QString& where)
    {
        std::vector<engine::CubicBezier> pieces;
        if (s.nurbs) {
            engine::NurbsCubics cubics = engine::nurbsToCubics(*s.nurbs, m_tolerance);
            if (!cubics.exact)
                ++m_approximatedSplines;
            pieces = std::move(cubics.pieces);
        }
        for (const dxf::Part& part : s.parts) {
            if (const auto* z = std::get_if<engine::CubicBezier>(&part)) {
                pieces.push_back(*z);
                continue;
            }
            const auto& a = std::get<dxf::ArcPart>(part);
            std::vector<engine::CubicBezier> arc = engine::arcCubics(a.arc, m_tolerance);
            if (arc.empty())
                continue;
            arc.front().p0 = a.from;  // exactly the vertices the file gives
            arc.back().p3 = a.to;
            pieces.insert(pieces.end(), arc.begin(), arc.end());
            m_arcs = true;
        }
        if (pieces.empty()) {
            m_out.notes.push_back({ImportNote::Kind::Error, where, tr("it draws nothing; it is left out")});
            return false;
        }
        spec.kind = engine::CurveKind::Bezier;
        spec.points.reserve(3 * pieces.size() + 1);
        spec.points.push_back(pieces.front().p0);
        for (const engine::CubicBezier& z : pieces)
            spec.points.insert(spec.points.end(), {z.c1, z.c2, z.p3});
        const double gap = (spec.points.back() - spec.points.front()).norm();
        if (spec.points.size() >= 4 && (gap == 0.0 || (s.closed && gap <= m_tolerance))) {
            spec.points.pop_back();  // the last anchor is the first
            spec.closed = true;
        }
        return true;
    }

    // A spline given by fit points only (spec.points, scaled): the natural cubic spline through
    // them, chordal, so without repeated neighbours; false (with a note) when one point is left.
    bool fitSpline(const dxf::Shape& s, engine::CurveSpec& spec, const QString& where)
    {
        spec.kind = engine::CurveKind::Natural;
        spec.parameterization = engine::Parameterization::Chordal;
        std::vector<Vec3>& p = spec.points;
        // neighbours the chordal knots cannot tell apart, as the engine judges them: equal, or
        // so near that the chord's squared length underflows to zero
        const auto together = [](const Vec3& a, const Vec3& b) { return !((b - a).squaredNorm() > 0.0); };
        p.erase(std::unique(p.begin(), p.end(), together), p.end());
        if (s.closed && p.size() > 2 && together(p.back(), p.front()))
            p.pop_back();  // the closing chord is the spline's own: a repeated first point would be a zero one
        if (p.size() < 2) {
            m_out.notes.push_back({ImportNote::Kind::Error, where, tr("its fit points are all one point: it draws nothing; it is left out")});
            return false;
        }
        spec.closed = s.closed && p.size() >= 3;
        ++m_fitSplines;
        return true;
    }

    void report()
    {
        const QString units = model::unitsName(m_out.units);
        const QString within = QString::number(m_tolerance * std::abs(m_factor), 'g', 3);
        if (m_arcs)
            m_out.notes.push_back({ImportNote::Kind::Approximated, {},
                                   tr("arcs, circles, ellipses and polyline bulges drawn as cubic pieces within %1 %2").arg(within, units)});
        if (m_approximatedSplines > 0)
            m_out.notes.push_back({ImportNote::Kind::Approximated, {},
                                   tr("rational or higher-degree splines drawn as cubic pieces within %1 %2 (splines: %3)")
                                       .arg(within, units).arg(m_approximatedSplines)});
        if (m_fitSplines > 0)
            m_out.notes.push_back({ImportNote::Kind::Approximated, {},
                                   tr("splines given by fit points only are natural cubic splines through them (splines: %1); "
                                      "the CAD program's own curve may differ slightly")
                                       .arg(m_fitSplines)});
        for (const auto& [type, count] : m_in.skipped)
            m_out.notes.push_back({ImportNote::Kind::Skipped, text(m_in.firstSkipped[type]),
                                   tr("%1 draws no curve and is not imported (%2 such entities)").arg(text(type)).arg(count)});
    }

    dxf::Collected m_in;
    const DxfReadOptions m_options;
    const QString m_source;
    ImportedDrawing m_out;
    std::vector<Placed> m_placed;
    std::vector<std::string> m_active;  // blocks being inserted, against cycles
    QHash<QString, int> m_perLayer;
    double m_factor = 1.0, m_tolerance = 1e-9;
    bool m_arcs = false;
    int m_approximatedSplines = 0, m_fitSplines = 0;
};

// A line "SECTION" after a line "0": the start of a DXF section.
bool hasSection(const QByteArray& data)
{
    for (qsizetype at = data.indexOf("SECTION"); at >= 0; at = data.indexOf("SECTION", at + 1)) {
        const qsizetype start = data.lastIndexOf('\n', at) + 1, end = data.indexOf('\n', at);
        if (data.mid(start, (end < 0 ? data.size() : end) - start).trimmed() != "SECTION")
            continue;
        const qsizetype previous = start >= 2 ? data.lastIndexOf('\n', start - 2) + 1 : -1;
        if (previous >= 0 && data.mid(previous, start - 1 - previous).trimmed() == "0")
            return true;
    }
    return false;
}

}  // namespace

QColor aciColor(int index)
{
    static const QRgb palette[256] = {
#include "io/aci_palette.inc"
    };
    if (index == 7)
        return QColor(Qt::black);  // white on a dark screen, black on paper
    return QColor(palette[std::clamp(index, 0, 255)]);
}

std::variant<ImportedDrawing, Error> readDxf(const QByteArray& data, const QString& source, const DxfReadOptions& options)
{
    if (data.trimmed().isEmpty())
        return Error{source, {}, tr("the file is empty")};
    if (data.startsWith("AutoCAD Binary DXF"))
        return Error{source, {}, tr("a binary DXF file: save it as an ASCII DXF")};
    if (!hasSection(data))
        return Error{source, {}, tr("no DXF drawing: the file has no sections a DXF reader knows")};
    dxf::Collected collected = dxf::collect(data, options.entityLimit);
    if (collected.tooMany)
        return Error{source, {}, tr("the file has more than %1 entities").arg(options.entityLimit)};
    return Converter(std::move(collected), options, source).run();
}

std::variant<ImportedDrawing, Error> importDxfFile(const QString& path, const DxfReadOptions& options)
{
    auto bytes = importedBytes(path, maxDxfFileBytes, tr("a DXF file"));
    if (auto* e = std::get_if<Error>(&bytes))
        return std::move(*e);
    return readDxf(std::get<QByteArray>(bytes), QFileInfo(path).fileName(), options);
}

}  // namespace curves::io
