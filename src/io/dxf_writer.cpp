#include "io/dxf_writer.h"

#include "engine/analysis.h"
#include "io/project_writer.h"

#include <dl_dxf.h>
#include <dl_writer_ascii.h>

#include <QHash>
#include <QList>
#include <QString>

#include <cctype>
#include <charconv>
#include <cstring>
#include <span>

namespace curves::io {

namespace {

// A dxflib writer into a ChunkedText (the base class's file is never written: all output methods
// are overridden), so the DXF streams to the file it is committed to atomically; or, while
// `capture` is set, into that buffer.
class BufferWriter final : public DL_WriterA {
public:
    explicit BufferWriter(ChunkedText& out) : DL_WriterA("/dev/null", DL_Codes::AC1015), m_out(out) {}
    void dxfReal(int gc, double value) const override
    {
        char text[maxNumberText];
        line(gc, std::string_view(text, std::size_t(writeNumber(text, value) - text)));
    }
    void dxfInt(int gc, int value) const override
    {
        char text[16];
        line(gc, std::string_view(text, std::size_t(std::to_chars(text, text + sizeof text, value).ptr - text)));
    }
    void dxfHex(int gc, int value) const override
    {
        char text[16];
        char* end = std::to_chars(text, text + sizeof text, unsigned(value), 16).ptr;
        for (char* c = text; c < end; ++c)
            *c = char(std::toupper(static_cast<unsigned char>(*c)));
        line(gc, std::string_view(text, std::size_t(end - text)));
    }
    void dxfString(int gc, const char* value) const override { line(gc, value); }
    void dxfString(int gc, const std::string& value) const override { line(gc, value); }
    void setCapture(QByteArray* capture) { m_capture = capture; }

private:
    void line(int gc, std::string_view value) const
    {
        char digits[12], code[16];
        const auto count = std::size_t(std::to_chars(digits, digits + sizeof digits, gc).ptr - digits);
        const std::size_t pad = count < 3 ? 3 - count : 0;  // right-justified in three columns
        std::memset(code, ' ', pad);
        std::memcpy(code + pad, digits, count);
        const std::string_view text(code, pad + count);
        if (m_capture) {
            m_capture->append(text.data(), qsizetype(text.size())).append('\n').append(value.data(), qsizetype(value.size())).append('\n');
            return;
        }
        m_out.appendLine(text, value);
    }
    ChunkedText& m_out;
    QByteArray* m_capture = nullptr;
};

// The nearest of the standard AutoCAD colours 1-9.
int nearestAci(const QColor& c)
{
    static const int rgb[9][3] = {{255, 0, 0}, {255, 255, 0}, {0, 255, 0}, {0, 255, 255}, {0, 0, 255},
                                  {255, 0, 255}, {0, 0, 0}, {128, 128, 128}, {192, 192, 192}};
    int best = 7, bestDistance = INT_MAX;
    for (int i = 0; i < 9; ++i) {
        const int dr = c.red() - rgb[i][0], dg = c.green() - rgb[i][1], db = c.blue() - rgb[i][2];
        const int d = dr * dr + dg * dg + db * db;
        if (d < bestDistance) {
            bestDistance = d;
            best = i + 1;
        }
    }
    return best;
}

// "C3-Leaf": unique by its index, without the characters DXF forbids in names.
std::string layerName(std::size_t index, const QString& name)
{
    QString clean;
    for (const QChar ch : name)
        clean += QStringLiteral("<>/\\\":;?*|=`,").contains(ch) || ch.unicode() < 32 ? QLatin1Char('_') : ch;
    return QStringLiteral("C%1-%2").arg(index + 1).arg(clean.left(200)).toStdString();
}

int insertionUnits(model::Units units)
{
    return units == model::Units::Inches ? 1 : 4;  // CAD has no pixel: px drawings are written in mm
}

// What is written for one curve: its layer and entity attributes, its pieces and the factor to
// the file's units (applied as they are written, a block of pieces at a time).
struct CurveOut {
    std::string layer;
    DL_Attributes attributes;
    const DrawnCurve* curve = nullptr;
    double scale = 1.0;
    [[nodiscard]] std::size_t size() const { return curve->pieceCount(); }
    [[nodiscard]] bool closed() const { return curve->closed; }
    [[nodiscard]] bool planar() const { return curve->planar; }
    // visit(piece) for pieces [first, first + count), scaled to the file's units.
    template <typename Visit>
    void forEachPiece(std::size_t first, std::size_t count, Visit&& visit) const
    {
        std::vector<engine::CubicBezier> block;
        for (std::size_t at = first; at < first + count; at += engine::PieceSource::blockSize) {
            curve->source.piecesInto(at, std::min(engine::PieceSource::blockSize, first + count - at), block);
            for (const engine::CubicBezier& z : block)
                visit(scale == 1.0 ? z : engine::CubicBezier{z.p0 * scale, z.c1 * scale, z.c2 * scale, z.p3 * scale});
        }
    }
};

// One SPLINE of pieces [first, first + count).
void writeSpline(DL_Dxf& dxf, BufferWriter& w, const CurveOut& c, std::size_t first, std::size_t count)
{
    const std::vector<double> knots = bezierKnots(count);
    DL_SplineData spline(3, int(knots.size()), int(3 * count + 1), 0, c.planar() ? 8 : 0);
    dxf.writeSpline(w, spline, c.attributes);
    for (double k : knots)
        dxf.writeKnot(w, DL_KnotData(k));
    auto control = [&](const engine::Vec3& p) { dxf.writeControlPoint(w, DL_ControlPointData(p.x(), p.y(), p.z(), 1.0)); };
    bool started = false;
    c.forEachPiece(first, count, [&](const engine::CubicBezier& z) {
        if (!started)
            control(z.p0);
        started = true;
        control(z.c1);
        control(z.c2);
        control(z.p3);
    });
}

// One SPLINE a piece. They differ only in their handles and control points, so the first is
// written by dxflib and its other lines are copied for the rest (a million pieces are written in
// a fraction of the time, byte for byte as dxflib writes them).
void writeSplinePerPiece(DL_Dxf& dxf, BufferWriter& w, ChunkedText& out, const CurveOut& c)
{
    if (c.size() == 0)
        return;
    QByteArray first;
    w.setCapture(&first);
    writeSpline(dxf, w, c, 0, 1);
    w.setCapture(nullptr);
    out.append(std::string_view(first.constData(), std::size_t(first.size())));
    // "  0\nSPLINE\n", the handle's two lines, then everything up to the first control point
    const QList<QByteArray> lines = first.split('\n');
    QByteArray head, rest;
    for (qsizetype i = 0; i + 1 < lines.size(); i += 2) {
        if (lines[i] == " 10")
            break;
        QByteArray& part = i == 0 ? head : rest;
        if (i != 2)  // the handle
            part += lines[i] + '\n' + lines[i + 1] + '\n';
    }
    const std::string_view headText(head.constData(), std::size_t(head.size())), restText(rest.constData(), std::size_t(rest.size()));
    auto control = [&](const engine::Vec3& p) { dxf.writeControlPoint(w, DL_ControlPointData(p.x(), p.y(), p.z(), 1.0)); };
    c.forEachPiece(1, c.size() - 1, [&](const engine::CubicBezier& z) {
        out.append(headText);
        w.handle();
        out.append(restText);
        control(z.p0);
        control(z.c1);
        control(z.c2);
        control(z.p3);
    });
}

// The curve as a polyline within `tolerance`: LWPOLYLINE in the plane, a 3-D POLYLINE in space.
void writePolyline(BufferWriter& w, const CurveOut& c, double tolerance)
{
    std::vector<engine::Vec3> vertices;
    c.forEachPiece(0, c.size(), [&](const engine::CubicBezier& z) {
        if (vertices.empty())
            vertices.push_back(z.p0);
        engine::flattenPiece(z, tolerance, [&](const engine::Vec3& p) { vertices.push_back(p); });
    });
    if (c.closed() && vertices.size() > 2)
        vertices.pop_back();  // the closed flag joins the last vertex to the first
    const int flags = (c.closed() ? 1 : 0) | (c.planar() ? 0 : 8);
    if (c.planar()) {
        w.entity("LWPOLYLINE");
        w.dxfString(100, "AcDbEntity");
        w.entityAttributes(c.attributes);
        w.dxfString(100, "AcDbPolyline");
        w.dxfInt(90, int(vertices.size()));
        w.dxfInt(70, flags);
        for (const engine::Vec3& p : vertices) {
            w.dxfReal(10, p.x());
            w.dxfReal(20, p.y());
        }
        return;
    }
    w.entity("POLYLINE");
    w.dxfString(100, "AcDbEntity");
    w.entityAttributes(c.attributes);
    w.dxfString(100, "AcDb3dPolyline");
    w.dxfInt(66, 1);
    w.coord(10, 0.0, 0.0, 0.0);
    w.dxfInt(70, flags);
    for (const engine::Vec3& p : vertices) {
        w.entity("VERTEX");
        w.dxfString(100, "AcDbEntity");
        w.dxfString(8, c.layer);
        w.dxfString(100, "AcDbVertex");
        w.dxfString(100, "AcDb3dPolylineVertex");
        w.coord(10, p.x(), p.y(), p.z());
        w.dxfInt(70, 32);
    }
    w.entity("SEQEND");
    w.dxfString(100, "AcDbEntity");
    w.dxfString(8, c.layer);
}

// dxflib writes the OBJECTS section without owner handles (group 330); readers such as ezdxf's
// audit then have to guess them. Each object's owner is the dictionary that lists it (groups 350
// and 360), the root dictionary's is 0: add the missing 330 right after each object's handle.
QByteArray withObjectOwners(const QByteArray& dxf)
{
    const QByteArray marker = "\nOBJECTS\n";
    const qsizetype found = dxf.indexOf(marker);
    if (found < 0)
        return dxf;
    const qsizetype start = found + marker.size();
    QList<QByteArray> lines = dxf.mid(start).split('\n');  // code, value, code, value, ...
    QHash<QByteArray, QByteArray> owner;
    QByteArray current;
    for (qsizetype i = 0; i + 1 < lines.size(); i += 2) {
        const QByteArray code = lines[i].trimmed(), value = lines[i + 1].trimmed();
        if (code == "5")
            current = value;
        else if ((code == "350" || code == "360") && !current.isEmpty())
            owner.insert(value, current);
    }
    QList<QByteArray> out;
    bool first = true;
    for (qsizetype i = 0; i + 1 < lines.size(); i += 2) {
        out << lines[i] << lines[i + 1];
        const bool handle = lines[i].trimmed() == "5";
        const bool hasOwner = i + 2 < lines.size() && lines[i + 2].trimmed() == "330";
        if (handle && !hasOwner) {
            out << QByteArray("330") << (first ? QByteArray("0") : owner.value(lines[i + 1].trimmed(), QByteArray("0")));
            first = false;
        } else if (handle) {
            first = false;
        }
    }
    if (lines.size() % 2 == 1)
        out << lines.back();
    return dxf.left(start) + out.join('\n');
}

}  // namespace

std::vector<double> bezierKnots(std::size_t segments)
{
    std::vector<double> knots{0, 0, 0, 0};
    for (std::size_t k = 1; k < segments; ++k)
        knots.insert(knots.end(), 3, double(k));
    knots.insert(knots.end(), 4, double(segments));
    return knots;
}

int nearestLineweight(double millimetres)
{
    static const int standard[] = {0, 5, 9, 13, 15, 18, 20, 25, 30, 35, 40, 50, 53, 60, 70, 80, 90, 100, 106, 120, 140, 158, 200, 211};
    const double hundredths = millimetres * 100.0;
    int best = 0;
    for (const int w : standard)
        if (std::abs(w - hundredths) < std::abs(best - hundredths))
            best = w;
    return best;
}

QByteArray dxfDocument(const Drawing& drawing, const ExportOptions& options)
{
    return collectText([&](ChunkedText& out) { writeDxf(drawing, options, out); });
}

void writeDxf(const Drawing& drawing, const ExportOptions& options, ChunkedText& out)
{
    const double toMm = model::millimetresPerUnit(drawing.units);
    const double scale = drawing.units == model::Units::Pixels ? toMm : 1.0;  // px are written as mm
    BufferWriter w(out);
    DL_Dxf dxf;
    // the sequence dxflib's manual gives for an AutoCAD-readable R2000 file
    dxf.writeHeader(w);
    w.dxfString(9, "$INSUNITS");
    w.dxfInt(70, insertionUnits(drawing.units));
    w.dxfString(9, "$MEASUREMENT");
    w.dxfInt(70, drawing.units == model::Units::Inches ? 0 : 1);
    w.sectionEnd();
    w.sectionTables();
    dxf.writeVPort(w);
    w.tableLinetypes(3);
    dxf.writeLinetype(w, DL_LinetypeData("BYBLOCK", "BYBLOCK", 0, 0, 0.0));
    dxf.writeLinetype(w, DL_LinetypeData("BYLAYER", "BYLAYER", 0, 0, 0.0));
    dxf.writeLinetype(w, DL_LinetypeData("CONTINUOUS", "Continuous", 0, 0, 0.0));
    w.tableEnd();
    w.tableLayers(int(drawing.curves.size()) + 1);
    dxf.writeLayer(w, DL_LayerData("0", 0), DL_Attributes("", DL_Codes::black, 100, "CONTINUOUS", 1.0));
    for (std::size_t i = 0; i < drawing.curves.size(); ++i)
        dxf.writeLayer(w, DL_LayerData(layerName(i, drawing.curves[i].name), 0),
                       DL_Attributes("", nearestAci(drawing.curves[i].color), 100, "CONTINUOUS", 1.0));
    w.tableEnd();
    w.tableStyle(1);
    // "Standard", as dxflib spells it: it then records the handle the DIMSTYLE refers to (else garbage)
    dxf.writeStyle(w, DL_StyleData("Standard", 0, 2.5, 1.0, 0.0, 0, 2.5, "txt", ""));
    w.tableEnd();
    dxf.writeView(w);
    dxf.writeUcs(w);
    w.tableAppid(1);
    dxf.writeAppid(w, "ACAD");
    w.tableEnd();
    dxf.writeDimStyle(w, 1, 1, 1, 1, 1);
    dxf.writeBlockRecord(w);
    w.tableEnd();
    w.sectionEnd();
    w.sectionBlocks();
    dxf.writeBlock(w, DL_BlockData("*Model_Space", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(w, "*Model_Space");
    dxf.writeBlock(w, DL_BlockData("*Paper_Space", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(w, "*Paper_Space");
    dxf.writeBlock(w, DL_BlockData("*Paper_Space0", 0, 0.0, 0.0, 0.0));
    dxf.writeEndBlock(w, "*Paper_Space0");
    w.sectionEnd();
    w.sectionEntities();
    for (std::size_t i = 0; i < drawing.curves.size(); ++i) {
        const DrawnCurve& d = drawing.curves[i];
        CurveOut c;
        c.layer = layerName(i, d.name);
        c.attributes = DL_Attributes(c.layer, nearestAci(d.color), int(d.color.rgb() & 0xffffffu), nearestLineweight(d.width * toMm), "BYLAYER");
        c.curve = &d;
        c.scale = scale;
        switch (options.dxfCurves) {
        case ExportOptions::DxfCurves::SplinePerCurve: writeSpline(dxf, w, c, 0, c.size()); break;
        case ExportOptions::DxfCurves::SplinePerPiece: writeSplinePerPiece(dxf, w, out, c); break;
        case ExportOptions::DxfCurves::Polyline:
            writePolyline(w, c, std::max(options.dxfToleranceMm, 1e-9) / (drawing.units == model::Units::Pixels ? 1.0 : toMm));
            break;
        }
    }
    w.sectionEnd();
    QByteArray objects;  // small: completed with its owners before it is written
    w.setCapture(&objects);
    dxf.writeObjects(w);
    dxf.writeObjectsEnd(w);
    w.dxfEOF();
    w.setCapture(nullptr);
    const QByteArray owned = withObjectOwners(objects);
    out.append(std::string_view(owned.constData(), std::size_t(owned.size())));
    out.flush();
}

}  // namespace curves::io
