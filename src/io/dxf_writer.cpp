#include "io/dxf_writer.h"

#include "io/project_writer.h"

#include <dl_dxf.h>
#include <dl_writer_ascii.h>

#include <QHash>
#include <QList>
#include <QString>

namespace curves::io {

namespace {

// A dxflib writer into memory: the base class's file is never written (all output methods are
// overridden), so the DXF can be committed atomically like every other export.
class BufferWriter final : public DL_WriterA {
public:
    explicit BufferWriter(QByteArray& out) : DL_WriterA("/dev/null", DL_Codes::AC1015), m_out(out) {}
    void dxfReal(int gc, double value) const override { line(gc, formatNumber(value)); }
    void dxfInt(int gc, int value) const override { line(gc, QByteArray::number(value)); }
    void dxfHex(int gc, int value) const override { line(gc, QByteArray::number(value, 16).toUpper()); }
    void dxfString(int gc, const char* value) const override { line(gc, QByteArray(value)); }
    void dxfString(int gc, const std::string& value) const override { line(gc, QByteArray::fromStdString(value)); }

private:
    void line(int gc, const QByteArray& value) const
    {
        m_out += QByteArray::number(gc).rightJustified(3, ' ') + '\n' + value + '\n';
    }
    QByteArray& m_out;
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
    switch (units) {
    case model::Units::Millimetres: return 4;
    case model::Units::Inches: return 1;
    case model::Units::Pixels: return 0;  // unitless: CAD has no pixel
    }
    return 0;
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

QByteArray dxfDocument(const Drawing& drawing)
{
    QByteArray out;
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
    dxf.writeStyle(w, DL_StyleData("standard", 0, 2.5, 1.0, 0.0, 0, 2.5, "txt", ""));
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
        const DrawnCurve& c = drawing.curves[i];
        const std::vector<double> knots = bezierKnots(c.pieces.size());
        const int controls = int(3 * c.pieces.size() + 1);
        bool planar = true;
        for (const engine::CubicBezier& z : c.pieces)
            planar = planar && z.p0.z() == 0 && z.c1.z() == 0 && z.c2.z() == 0 && z.p3.z() == 0;
        DL_SplineData spline(3, int(knots.size()), controls, 0, planar ? 8 : 0);
        dxf.writeSpline(w, spline, DL_Attributes(layerName(i, c.name), 256, -1, "BYLAYER", 1.0));
        for (double k : knots)
            dxf.writeKnot(w, DL_KnotData(k));
        auto control = [&](const engine::Vec3& p) { dxf.writeControlPoint(w, DL_ControlPointData(p.x(), p.y(), p.z(), 1.0)); };
        control(c.pieces.front().p0);
        for (const engine::CubicBezier& z : c.pieces) {
            control(z.c1);
            control(z.c2);
            control(z.p3);
        }
    }
    w.sectionEnd();
    dxf.writeObjects(w);
    dxf.writeObjectsEnd(w);
    w.dxfEOF();
    return withObjectOwners(out);
}

}  // namespace curves::io
