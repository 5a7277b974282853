// DXF drawings read as curves (io/dxf_reader): our own exports of every example come back to the
// same Bézier pieces in space; files written by ezdxf (tests/data/dxf, made by make.py) bring
// every entity the reader claims at the right size and place, with their colours, lineweights
// and layer states; bad input gives its note or error naming the entity.

#include "engine/piecewise_curve.h"
#include "io/drawing.h"
#include "io/dxf_reader.h"
#include "io/exporter.h"
#include "io/project_file.h"

#include "support/bad_files.h"
#include "support/import_support.h"

#include <QDir>
#include <QTest>

#include <cmath>
#include <numbers>

using namespace curves;
using engine::Vec3;
using test::named;
using test::noteContaining;

namespace {

io::ImportedDrawing read(const QString& file, std::optional<model::Units> units = std::nullopt)
{
    io::DxfReadOptions options;
    options.units = units;
    auto r = io::importDxfFile(QStringLiteral(CURVES_TEST_DATA "/dxf/") + file, options);
    if (const auto* e = std::get_if<io::Error>(&r)) {
        qWarning("%s", qPrintable(e->text()));
        return {};
    }
    return std::get<io::ImportedDrawing>(std::move(r));
}

QString error(const QByteArray& dxf, qint64 pointLimit = 10'000'000)
{
    io::DxfReadOptions options;
    options.pointLimit = pointLimit;
    auto r = io::readDxf(dxf, QStringLiteral("bad.dxf"), options);
    const auto* e = std::get_if<io::Error>(&r);
    return e ? e->text() : QString();
}

// The cubic pieces a curve draws.
std::vector<engine::CubicBezier> pieces(const model::CurveData& c)
{
    const auto built = engine::PiecewiseCurve::build(c.spec);
    const auto* curve = std::get_if<engine::PiecewiseCurve>(&built);
    return curve ? curve->bezier() : std::vector<engine::CubicBezier>();
}

// The largest distance of a curve's points (at 20 parameters a piece) from a circle in the plane z = centre.z.
double offCircle(const model::CurveData& c, const Vec3& centre, double r)
{
    double worst = 0;
    for (const engine::CubicBezier& z : pieces(c))
        for (int i = 0; i <= 20; ++i) {
            const Vec3 d = z.point(i / 20.0) - centre;
            worst = std::max({worst, std::abs(std::hypot(d.x(), d.y()) - r), std::abs(d.z())});
        }
    return worst;
}

// A DXF of one entity (R12 style: no tables needed).
QByteArray entities(const QByteArray& body)
{
    return "0\nSECTION\n2\nENTITIES\n" + body + "0\nENDSEC\n0\nEOF\n";
}

}  // namespace

class TestDxfImport : public QObject {
    Q_OBJECT

private slots:
    void ourExportsReadBackExactly()
    {
        const QDir examples(QStringLiteral(CURVES_SOURCE_DIR "/resources/examples"));
        const QStringList files = examples.entryList({QStringLiteral("*.curves")});
        QVERIFY(files.size() >= 10);
        for (const QString& file : files) {
            auto loaded = io::loadProject(examples.filePath(file));
            QVERIFY2(std::holds_alternative<io::LoadedProject>(loaded), qPrintable(file));
            const model::Project& project = std::get<io::LoadedProject>(loaded).project;
            io::ExportOptions options;
            options.curves = io::ExportOptions::Curves::All;
            const io::Drawing drawing = io::collectDrawing(project, options);
            auto bytes = io::exportBytes(drawing, io::ExportFormat::Dxf, options, QStringLiteral("x.dxf"));
            QVERIFY(std::holds_alternative<QByteArray>(bytes));
            auto read = io::readDxf(std::get<QByteArray>(bytes), file);
            QVERIFY2(std::holds_alternative<io::ImportedDrawing>(read), qPrintable(file));
            const io::ImportedDrawing& back = std::get<io::ImportedDrawing>(read);
            QCOMPARE(back.units, project.units);
            QCOMPARE(back.curves.size(), drawing.curves.size());
            double extent = 0;
            for (const io::DrawnCurve& d : drawing.curves)
                for (const engine::CubicBezier& z : d.pieces())
                    extent = std::max({extent, z.p0.norm(), z.c1.norm(), z.c2.norm(), z.p3.norm()});
            for (std::size_t i = 0; i < drawing.curves.size(); ++i) {
                const model::CurveData& c = back.curves[i];
                const io::DrawnCurve& d = drawing.curves[i];
                QVERIFY2(c.name == d.name, qPrintable(file + QStringLiteral(": ") + c.name));
                QCOMPARE(c.spec.kind, engine::CurveKind::Bezier);
                QCOMPARE(c.spec.closed, d.closed);
                const std::vector<engine::CubicBezier> got = pieces(c);
                const std::vector<engine::CubicBezier> sent = d.pieces();
                QCOMPARE(got.size(), sent.size());
                double worst = 0;
                for (std::size_t k = 0; k < got.size(); ++k)
                    worst = std::max({worst, (got[k].p0 - sent[k].p0).norm(), (got[k].c1 - sent[k].c1).norm(),
                                      (got[k].c2 - sent[k].c2).norm(), (got[k].p3 - sent[k].p3).norm()});
                QVERIFY2(worst <= 1e-9 * extent, qPrintable(file + QStringLiteral(": %1 off by %2").arg(c.name).arg(worst)));
                QCOMPARE(c.spec.dimension, std::any_of(sent.begin(), sent.end(), [](const engine::CubicBezier& z) {
                             return z.p0.z() != 0 || z.c1.z() != 0 || z.c2.z() != 0 || z.p3.z() != 0;
                         }) ? 3 : 2);
            }
            QVERIFY2(back.notes.empty(), qPrintable(back.notes.empty() ? QString() : back.notes.front().text()));
        }
    }

    void everyEntityArrivesInPlace()
    {
        const io::ImportedDrawing d = read(QStringLiteral("shapes-r2018.dxf"));
        QCOMPARE(d.units, model::Units::Millimetres);
        // LINE: exact, the layer's colour and lineweight
        const model::CurveData* line = named(d, QStringLiteral("Outline"));
        QVERIFY(line);
        QCOMPARE(line->spec.points, (std::vector<Vec3>{{0, 0, 0}, {100.0 / 3, 0, 0}, {200.0 / 3, 0, 0}, {100, 0, 0}}));
        QCOMPARE(line->style.color, QColor(255, 0, 0));
        QCOMPARE(line->style.width, 0.5);
        // ARC: 0° to 90° about (50, 50), radius 20, within 1e-9 of the drawing's size
        const model::CurveData* arc = named(d, QStringLiteral("Outline 2"));
        QCOMPARE(arc->spec.points.front(), Vec3(70, 50, 0));
        QVERIFY((arc->spec.points.back() - Vec3(50, 70, 0)).norm() < 1e-13);
        QVERIFY(offCircle(*arc, Vec3(50, 50, 0), 20) < 1e-9 * 400);
        // CIRCLE on a layer with a true colour
        const model::CurveData* circle = named(d, QStringLiteral("Truecolor"));
        QVERIFY(circle->spec.closed);
        QCOMPARE(circle->style.color, QColor(0x1f, 0x77, 0xb4));
        QVERIFY(offCircle(*circle, Vec3(150, 50, 0), 10) < 1e-9 * 400);
        // ELLIPSE: half of one, and a whole one with its own true colour
        const model::CurveData* half = named(d, QStringLiteral("Outline 3"));
        QVERIFY(!half->spec.closed);
        QCOMPARE(half->spec.points.front(), Vec3(30, 100, 0));
        QVERIFY((half->spec.points.back() - Vec3(-30, 100, 0)).norm() < 1e-13);
        const model::CurveData* whole = named(d, QStringLiteral("Outline 4"));
        QVERIFY(whole->spec.closed);
        QCOMPARE(whole->style.color, QColor(0x33, 0x66, 0x99));
        QVERIFY((whole->spec.points.front() - Vec3(100, 120, 0)).norm() < 1e-13);  // the major axis points up
        // LWPOLYLINE with bulges: a closed slot, its own lineweight; the vertices exact
        const model::CurveData* slot = named(d, QStringLiteral("Outline 5"));
        QVERIFY(slot->spec.closed);
        QCOMPARE(slot->style.width, 0.35);
        for (const Vec3& vertex : {Vec3(0, 150, 0), Vec3(40, 150, 0), Vec3(40, 170, 0), Vec3(0, 170, 0)})
            QVERIFY(std::find(slot->spec.points.begin(), slot->spec.points.end(), vertex) != slot->spec.points.end());
        double farthest = 0;  // the half circle on the right reaches x = 50
        for (const engine::CubicBezier& z : pieces(*slot))
            for (int i = 0; i <= 20; ++i)
                farthest = std::max(farthest, z.point(i / 20.0).x());
        QVERIFY(std::abs(farthest - 50) < 1e-7);
        // 3-D POLYLINE keeps z
        const model::CurveData* space = named(d, QStringLiteral("Outline 6"));
        QCOMPARE(space->spec.dimension, 3);
        QCOMPARE(space->spec.points.back(), Vec3(20, 200, 10));
        // SPLINE: a clamped cubic from control points, exact: its ends are its end control points
        const model::CurveData* spline = named(d, QStringLiteral("Outline 7"));
        QCOMPARE(spline->spec.kind, engine::CurveKind::Bezier);
        QCOMPARE(spline->spec.points.size(), std::size_t(7));  // two spans
        QCOMPARE(spline->spec.points.front(), Vec3(0, 250, 0));
        QCOMPARE(spline->spec.points.back(), Vec3(60, 240, 0));
        // a rational quadratic: the quarter circle within the tolerance
        const model::CurveData* rational = named(d, QStringLiteral("Outline 8"));
        QVERIFY(offCircle(*rational, Vec3(100, 250, 0), 10) < 1e-9 * 400);
        QVERIFY(noteContaining(d, QStringLiteral("rational or higher-degree splines drawn as cubic pieces")));
        // fit points only: a natural spline through them
        const model::CurveData* fit = named(d, QStringLiteral("Outline 9"));
        QCOMPARE(fit->spec.kind, engine::CurveKind::Natural);
        QCOMPARE(fit->spec.points, (std::vector<Vec3>{{150, 250, 0}, {160, 260, 0}, {170, 250, 0}, {180, 260, 0}}));
        QCOMPARE(noteContaining(d, QStringLiteral("fit points only"))->kind, io::ImportNote::Kind::Approximated);
        // an ARC seen from below: the arbitrary axis algorithm mirrors x
        const model::CurveData* below = named(d, QStringLiteral("Outline 10"));
        QCOMPARE(below->spec.points.front(), Vec3(-25, 300, 0));
        QVERIFY(offCircle(*below, Vec3(-20, 300, 0), 5) < 1e-9 * 400);
        // layer states
        QVERIFY(!named(d, QStringLiteral("Off"))->visible);
        QVERIFY(!named(d, QStringLiteral("Frozen"))->visible);
        QVERIFY(named(d, QStringLiteral("Locked"))->locked);
        QVERIFY(named(d, QStringLiteral("Locked"))->visible);
        // a block inserted turned by 90° and scaled 2 about its base point, BYBLOCK colour and layer 0 from the insert
        const model::CurveData* tick = named(d, QStringLiteral("Outline 11"));
        QVERIFY(tick);
        QVERIFY((tick->spec.points.front() - Vec3(200, -10, 0)).norm() < 1e-12);
        QVERIFY((tick->spec.points.back() - Vec3(200, 10, 0)).norm() < 1e-12);
        QCOMPARE(tick->style.color, QColor(0, 255, 0));
        const model::CurveData* plain = named(d, QStringLiteral("Notes"));
        QCOMPARE(plain->spec.points.front(), Vec3(195, 50, 0));
        QCOMPARE(plain->style.color, QColor(0, 0, 0));  // ACI 7 is black on paper
        // text is counted, not dropped unsaid
        const io::ImportNote* text = noteContaining(d, QStringLiteral("TEXT draws no curve"));
        QVERIFY(text);
        QCOMPARE(text->kind, io::ImportNote::Kind::Skipped);
        QVERIFY(text->text().contains(QStringLiteral("2 such entities")));
        QVERIFY(text->location.startsWith(QStringLiteral("TEXT (handle ")));
        QVERIFY(!d.firstError());
        QCOMPARE(d.curves.size(), std::size_t(16));
    }

    void unitsFromTheHeader()
    {
        const io::ImportedDrawing inches = read(QStringLiteral("inches-r2000.dxf"));
        QCOMPARE(inches.units, model::Units::Inches);
        QCOMPARE(inches.curves.front().spec.points.back(), Vec3(2, 1, 0));
        QVERIFY(std::abs(inches.curves.front().style.width - 0.25 / 25.4) < 1e-15);  // the default lineweight, 0.25 mm
        const io::ImportedDrawing mm = read(QStringLiteral("inches-r2000.dxf"), model::Units::Millimetres);
        QCOMPARE(mm.units, model::Units::Millimetres);
        QCOMPARE(mm.curves.front().spec.points.back(), Vec3(50.8, 25.4, 0));
        // a clockwise bulge of -0.5 from (0, 0) to (2, 0) rises above the chord by its sagitta, 0.5
        // (the arc about (1, -0.75) of radius 1.25, as ezdxf's bulge_to_arc gives it)
        double highest = 0;
        for (const engine::CubicBezier& z : pieces(inches.curves.front()))
            for (int i = 0; i <= 400; ++i)
                if (const Vec3 p = z.point(i / 400.0); p.x() < 1.999)  // the arc, not the line up from (2, 0)
                    highest = std::max(highest, p.y());
        QVERIFY2(std::abs(highest - 0.5) < 1e-6, qPrintable(QString::number(highest)));
        const io::ImportedDrawing old = read(QStringLiteral("polyline-r12.dxf"));
        QCOMPARE(old.units, model::Units::Millimetres);  // unitless, metric by default
        QCOMPARE(old.curves.size(), std::size_t(1));
        QCOMPARE(old.curves.front().spec.points.back(), Vec3(20, 10, 0));
    }

    void badEntitiesAreNamed()
    {
        io::DxfReadOptions options;
        const auto read = [&](const QByteArray& dxf) {
            auto r = io::readDxf(dxf, QStringLiteral("bad.dxf"), options);
            return std::holds_alternative<io::ImportedDrawing>(r) ? std::get<io::ImportedDrawing>(std::move(r)) : io::ImportedDrawing();
        };
        // a spline whose knots do not fit its control points
        const io::ImportedDrawing d = read(entities("0\nSPLINE\n5\n2F\n8\nParts\n70\n8\n71\n3\n72\n5\n73\n4\n"
                                                    "40\n0\n40\n0\n40\n0\n40\n1\n40\n1\n"
                                                    "10\n0\n20\n0\n30\n0\n10\n1\n20\n1\n30\n0\n10\n2\n20\n0\n30\n0\n10\n3\n20\n1\n30\n0\n"
                                                    "0\nINSERT\n5\n30\n8\nParts\n2\nNOWHERE\n10\n0\n20\n0\n30\n0\n"));
        QCOMPARE(d.curves.size(), std::size_t(0));
        QCOMPARE(d.notes.size(), std::size_t(2));
        QCOMPARE(d.notes[0].text(), QStringLiteral("INSERT (handle 30) on layer Parts: the block \"NOWHERE\" is not in the file"));
        QCOMPARE(d.notes[1].text(), QStringLiteral("SPLINE (handle 2F) on layer Parts: 5 knots, expected 8 for 4 control points of degree 3; it is left out"));
        QCOMPARE(d.firstError()->kind, io::ImportNote::Kind::Error);
        // fit points that repeat (found by fuzz_dxf_reader): one point is left out; a closed A, B, A
        // loses its repeated first point and is the open natural spline A-B, which the engine solves
        const QByteArray fit = "0\nSPLINE\n5\n40\n8\n0\n70\n9\n71\n3\n72\n0\n73\n0\n74\n3\n";
        const io::ImportedDrawing one = read(entities(fit + "11\n5\n21\n5\n31\n0\n11\n5\n21\n5\n31\n0\n11\n5\n21\n5\n31\n0\n"));
        QCOMPARE(one.curves.size(), std::size_t(0));
        QVERIFY(noteContaining(one, QStringLiteral("fit points are all one point")));
        const io::ImportedDrawing aba = read(entities(fit + "11\n5\n21\n5\n31\n0\n11\n6\n21\n5\n31\n0\n11\n5\n21\n5\n31\n0\n"));
        QCOMPARE(aba.curves.size(), std::size_t(1));
        QCOMPARE(aba.curves.front().spec.points, (std::vector<Vec3>{{5, 5, 0}, {6, 5, 0}}));
        QVERIFY(!aba.curves.front().spec.closed);
        QVERIFY(std::holds_alternative<engine::PiecewiseCurve>(engine::PiecewiseCurve::build(aba.curves.front().spec)));
        // fit points 1e-200 apart (found by fuzz_dxf_reader): not equal, but the chord's squared
        // length is zero, which chordal knots cannot use: the second is left out
        const io::ImportedDrawing near = read(entities(fit + "11\n0\n21\n0\n31\n0\n11\n1e-200\n21\n0\n31\n0\n11\n5\n21\n5\n31\n0\n"));
        QCOMPARE(near.curves.size(), std::size_t(1));
        QCOMPARE(near.curves.front().spec.points, (std::vector<Vec3>{{0, 0, 0}, {5, 5, 0}}));
        QVERIFY(std::holds_alternative<engine::PiecewiseCurve>(engine::PiecewiseCurve::build(near.curves.front().spec)));
        // a block that inserts itself
        const io::ImportedDrawing loop = read("0\nSECTION\n2\nBLOCKS\n0\nBLOCK\n8\n0\n2\nLOOP\n70\n0\n10\n0\n20\n0\n30\n0\n"
                                              "0\nINSERT\n8\n0\n2\nLOOP\n10\n1\n20\n0\n30\n0\n0\nLINE\n8\n0\n10\n0\n20\n0\n30\n0\n11\n1\n21\n0\n31\n0\n"
                                              "0\nENDBLK\n8\n0\n0\nENDSEC\n" + entities("0\nINSERT\n8\n0\n2\nLOOP\n10\n0\n20\n0\n30\n0\n"));
        QVERIFY(noteContaining(loop, QStringLiteral("inserts itself")));
        QVERIFY(loop.curves.size() >= 1 && loop.curves.size() <= 17);
        QCOMPARE(error(""), QStringLiteral("bad.dxf: the file is empty"));
        QCOMPARE(error("AutoCAD Binary DXF\r\n\x1a"), QStringLiteral("bad.dxf: a binary DXF file: save it as an ASCII DXF"));
        QCOMPARE(error("hello\nworld\n"), QStringLiteral("bad.dxf: no DXF drawing: the file has no sections a DXF reader knows"));
        QCOMPARE(error(entities("0\nLINE\n8\n0\n10\n0\n20\n0\n11\n1\n21\n1\n0\nLINE\n8\n0\n10\n0\n20\n0\n11\n1\n21\n1\n"), 6),
                 QStringLiteral("bad.dxf: LINE on layer 0: more than the limit of 6 points"));
        auto missing = io::importDxfFile(QDir::temp().filePath(QStringLiteral("no-such-file.dxf")));
        QVERIFY(std::get<io::Error>(missing).text().startsWith(QStringLiteral("no-such-file.dxf: cannot open")));
    }

    void countsBeyondTheFileAreLowered()
    {
        // dxflib allocates what a SPLINE or LWPOLYLINE declares before reading its items (found by
        // fuzz_dxf_reader: a count of 933 million knots asked for 7.4 GB); a count beyond what the
        // file could hold is lowered to that: the spline that lied is left out with a note, the
        // polyline (whose vertices dxflib counts as they come) reads whole
        io::DxfReadOptions options;
        const QByteArray dxf = entities(
            "0\nSPLINE\n5\n2F\n8\nParts\n70\n8\n71\n3\n72\n  2000000000\n73\n700000000\r\n"
            "40\n0\n40\n0\n40\n0\n40\n0\n40\n1\n40\n1\n40\n1\n40\n1\n"
            "10\n0\n20\n0\n30\n0\n10\n1\n20\n1\n30\n0\n10\n2\n20\n0\n30\n0\n10\n3\n20\n1\n30\n0\n"
            "0\nLWPOLYLINE\n5\n30\n8\nParts\n90\n530000000\n70\n0\n10\n0\n20\n5\n10\n4\n20\n5\n10\n4\n20\n9\n");
        auto r = io::readDxf(dxf, QStringLiteral("counts.dxf"), options);
        QVERIFY(std::holds_alternative<io::ImportedDrawing>(r));
        const io::ImportedDrawing& d = std::get<io::ImportedDrawing>(r);
        QCOMPARE(d.curves.size(), std::size_t(1));
        QCOMPARE(d.curves[0].spec.points.front(), Vec3(0, 5, 0));
        QCOMPARE(d.curves[0].spec.points.back(), Vec3(4, 9, 0));
        QVERIFY(noteContaining(d, QStringLiteral("SPLINE (handle 2F) on layer Parts:")));
    }

    void corpusOfBadFiles();

    void aciPalette()
    {
        QCOMPARE(io::aciColor(1), QColor(255, 0, 0));
        QCOMPARE(io::aciColor(5), QColor(0, 0, 255));
        QCOMPARE(io::aciColor(7), QColor(0, 0, 0));
        QCOMPARE(io::aciColor(8), QColor(128, 128, 128));
        QCOMPARE(io::aciColor(21), QColor(255, 159, 127));
        QCOMPARE(io::aciColor(255), QColor(255, 255, 255));
    }
};

// Every file of the bad-dxf corpus gives the message expected.tsv names: the refusal, or the first
// part it has wrong (what --import stops with).
void TestDxfImport::corpusOfBadFiles()
{
    const auto cases = test::badFiles(QStringLiteral("bad-dxf"));
    QVERIFY(cases.size() >= 7);
    for (const auto& [file, expected] : cases) {
        auto r = io::importDxfFile(QStringLiteral(CURVES_TEST_DATA "/bad-dxf/") + file);
        QString message;
        if (const auto* e = std::get_if<io::Error>(&r))
            message = e->location.isEmpty() ? e->message : e->location + QStringLiteral(": ") + e->message;
        else if (const io::ImportNote* n = std::get<io::ImportedDrawing>(r).firstError())
            message = n->text();
        QVERIFY2(message == expected, qPrintable(file + QStringLiteral(": ") + message));
    }
}

QTEST_GUILESS_MAIN(TestDxfImport)
#include "tst_dxf_import.moc"
