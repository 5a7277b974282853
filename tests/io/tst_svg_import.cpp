// SVG documents read as curves (io/svg_reader): our own exports of every example come back to the
// same Bézier pieces, Inkscape-written files (tests/data/svg/inkscape, made by make.sh) arrive at
// true size, every shape, transform, use, unit and colour syntax the reader claims, and each kind
// of bad input gives its note or error with the place.

#include "engine/bezier_nodes.h"
#include "io/drawing.h"
#include "io/exporter.h"
#include "io/project_file.h"
#include "io/svg_reader.h"
#include "io/svg_values.h"

#include "support/bad_files.h"
#include "support/import_support.h"

#include <QBuffer>
#include <QDir>
#include <QGuiApplication>
#include <QPainter>
#include <QPainterPath>
#include <QSvgGenerator>
#include <QTest>

#include <cmath>

using namespace curves;
using engine::Vec3;
using test::named;
using test::noteContaining;

namespace {

io::ImportedDrawing read(const QByteArray& svg, std::optional<model::Units> units = std::nullopt)
{
    io::SvgReadOptions options;
    options.units = units;
    auto r = io::readSvg(svg, QStringLiteral("test.svg"), options);
    if (const auto* e = std::get_if<io::Error>(&r)) {
        qWarning("%s", qPrintable(e->text()));
        return {};
    }
    return std::get<io::ImportedDrawing>(std::move(r));
}

QByteArray document(const QByteArray& body, const QByteArray& root = "width=\"100mm\" height=\"100mm\" viewBox=\"0 0 100 100\"")
{
    return "<svg xmlns=\"http://www.w3.org/2000/svg\" xmlns:xlink=\"http://www.w3.org/1999/xlink\" " + root + ">" + body + "</svg>";
}

QString error(const QByteArray& svg, qint64 pointLimit = 10'000'000, qint64 instanceLimit = 2'000'000)
{
    io::SvgReadOptions options;
    options.pointLimit = pointLimit;
    options.instanceLimit = instanceLimit;
    auto r = io::readSvg(svg, QStringLiteral("bad.svg"), options);
    const auto* e = std::get_if<io::Error>(&r);
    return e ? e->text() : QString();
}

double maxDistance(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    if (a.size() != b.size())
        return INFINITY;
    double worst = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        worst = std::max(worst, (a[i] - b[i]).norm());
    return worst;
}

// The anchors and controls of a drawn curve in the spec's layout.
std::vector<Vec3> layout(const io::DrawnCurve& c)
{
    std::vector<Vec3> points{c.start()};
    for (const engine::CubicBezier& z : c.pieces())
        points.insert(points.end(), {z.c1, z.c2, z.p3});
    if (c.closed)
        points.pop_back();
    for (Vec3& p : points)
        p.z() = 0;
    return points;
}

// The largest distance of a closed curve's anchors and piece midpoints from a circle.
double offCircle(const model::CurveData& c, const Vec3& centre, double r)
{
    const std::vector<Vec3>& p = c.spec.points;
    double worst = 0;
    for (std::size_t i = 0; i < p.size(); i += 3) {
        const engine::CubicBezier z{p[i], p[i + 1], p[i + 2], p[(i + 3) % p.size()]};
        for (const double t : {0.0, 0.25, 0.5, 0.75})
            worst = std::max(worst, std::abs((z.point(t) - centre).norm() - r));
    }
    return worst;
}

}  // namespace

class TestSvgImport : public QObject {
    Q_OBJECT

private slots:
    void ourExportsReadBackExactly();
    void unitsGiveTrueSize_data();
    void unitsGiveTrueSize();
    void transformsCompose();
    void shapesBecomeExactOrCloseCurves();
    void useOfSymbolsAndElements();
    void styleColoursAndWidths_data();
    void styleColoursAndWidths();
    void hiddenLockedAndNodeTypes();
    void inkscapeFilesArriveAtTrueSize();
    void qtSvgGeneratorOutputReads();
    void notesNameThePlace();
    void badDocumentsAreRefused();
    void corpusOfBadFiles();
};

void TestSvgImport::ourExportsReadBackExactly()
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
        auto bytes = io::exportBytes(io::collectDrawing(project, options), io::ExportFormat::Svg, options, QStringLiteral("x.svg"));
        QVERIFY(std::holds_alternative<QByteArray>(bytes));
        const io::Drawing drawing = io::collectDrawing(project, options);
        const io::ImportedDrawing back = read(std::get<QByteArray>(bytes));
        QCOMPARE(back.units, project.units);
        QCOMPARE(back.curves.size(), drawing.curves.size());
        const double tolerance = 1e-9 * std::hypot(drawing.width(), drawing.height());
        for (std::size_t i = 0; i < drawing.curves.size(); ++i) {
            const model::CurveData& c = back.curves[i];
            const io::DrawnCurve& d = drawing.curves[i];
            QVERIFY2(c.name == d.name, qPrintable(file + QStringLiteral(": ") + c.name));
            QCOMPARE(c.spec.kind, engine::CurveKind::Bezier);
            QCOMPARE(c.spec.closed, d.closed);
            QVERIFY2(maxDistance(c.spec.points, layout(d)) <= tolerance, qPrintable(file + QStringLiteral(": ") + c.name));
            QCOMPARE(c.style.color, d.color);
            QCOMPARE(c.style.width, d.width);
        }
        QVERIFY2(back.notes.empty(), qPrintable(back.notes.empty() ? QString() : back.notes.front().text()));
    }
}

void TestSvgImport::unitsGiveTrueSize_data()
{
    QTest::addColumn<QByteArray>("root");
    QTest::addColumn<std::optional<model::Units>>("into");
    QTest::addColumn<model::Units>("units");
    QTest::addColumn<double>("length");  // of the line from 0,0 to 100,0 in user units
    const auto mm = model::Units::Millimetres, in = model::Units::Inches, px = model::Units::Pixels;
    QTest::newRow("mm") << QByteArray("width=\"210mm\" height=\"297mm\" viewBox=\"0 0 210 297\"") << std::optional<model::Units>() << mm << 100.0;
    QTest::newRow("mm, quarter units") << QByteArray("width=\"100mm\" height=\"50mm\" viewBox=\"0 0 400 200\"")
                                        << std::optional<model::Units>() << mm << 25.0;
    QTest::newRow("cm") << QByteArray("width=\"10cm\" height=\"10cm\" viewBox=\"0 0 100 100\"") << std::optional<model::Units>() << mm << 100.0;
    QTest::newRow("in into mm") << QByteArray("width=\"1in\" height=\"1in\" viewBox=\"0 0 100 100\"") << std::optional(mm) << mm << 25.4;
    QTest::newRow("pt") << QByteArray("width=\"72pt\" height=\"72pt\" viewBox=\"0 0 100 100\"") << std::optional<model::Units>() << in << 1.0;
    QTest::newRow("px, no viewBox") << QByteArray("width=\"800\" height=\"600\"") << std::optional<model::Units>() << px << 100.0;
    QTest::newRow("px into mm") << QByteArray("width=\"96px\" height=\"96px\" viewBox=\"0 0 96 96\"") << std::optional(mm) << mm
                                 << 100.0 / 96.0 * 25.4;
    QTest::newRow("no size") << QByteArray("viewBox=\"0 0 50 50\"") << std::optional<model::Units>() << px << 100.0;
    QTest::newRow("only width") << QByteArray("width=\"50mm\" viewBox=\"0 0 100 20\"") << std::optional<model::Units>() << mm << 50.0;
    QTest::newRow("meet takes the smaller scale")
        << QByteArray("width=\"100mm\" height=\"10mm\" viewBox=\"0 0 100 100\"") << std::optional<model::Units>() << mm << 10.0;
}

void TestSvgImport::unitsGiveTrueSize()
{
    QFETCH(QByteArray, root);
    QFETCH(std::optional<model::Units>, into);
    QFETCH(model::Units, units);
    QFETCH(double, length);
    const io::ImportedDrawing d = read(document("<path d=\"M 0 0 L 100 0 M 0 0 L 0 100\"/>", root), into);
    QCOMPARE(d.units, units);
    QCOMPARE(d.curves.size(), std::size_t(2));
    const std::vector<Vec3>& along = d.curves[0].spec.points;
    QCOMPARE(along.size(), std::size_t(4));
    QVERIFY(std::abs(along.back().x() - length) <= 1e-12 * length);
    QCOMPARE(along.back().y(), 0.0);
    QVERIFY(d.curves[1].spec.points.back().y() < 0);  // y flipped: down in SVG, up in the drawing
}

void TestSvgImport::transformsCompose()
{
    const io::ImportedDrawing d = read(document(
        "<g transform=\"translate(10 20)\"><g transform=\"rotate(90)\"><path id=\"a\" d=\"M 1 0 L 2 0\"/></g></g>"
        "<path id=\"b\" transform=\"scale(2, 3) translate(1)\" d=\"M 1 1 L 2 1\"/>"
        "<path id=\"c\" transform=\"matrix(1 0 0 1 5 6)\" d=\"M 0 0 L 1 1\"/>"
        "<path id=\"d\" transform=\"rotate(180, 10, 10)\" d=\"M 0 0 L 1 0\"/>"
        "<path id=\"e\" transform=\"skewX(45)\" d=\"M 0 10 L 0 20\"/>"
        "<path id=\"f\" transform=\"skewY(45)\" d=\"M 10 0 L 20 0\"/>"
        "<svg x=\"50\" y=\"50\" width=\"20\" height=\"10\" viewBox=\"0 0 2 1\"><path id=\"g\" d=\"M 0 0 L 2 1\"/></svg>"));
    QCOMPARE(d.curves.size(), std::size_t(7));
    const auto ends = [&](const char* name) {
        const model::CurveData* c = named(d, QLatin1String(name));
        return c ? std::pair(c->spec.points.front(), c->spec.points.back()) : std::pair(Vec3(NAN, NAN, NAN), Vec3(NAN, NAN, NAN));
    };
    // rotate(90) is exact: (1, 0) → (0, 1), then translated; y flipped at the end
    QCOMPARE(ends("a").first, Vec3(10, -21, 0));
    QCOMPARE(ends("a").second, Vec3(10, -22, 0));
    QCOMPARE(ends("b").first, Vec3(4, -3, 0));  // translate first, then scale: the list applies right to left
    QCOMPARE(ends("c").second, Vec3(6, -7, 0));
    QCOMPARE(ends("d").second, Vec3(19, -20, 0));
    QVERIFY((ends("e").second - Vec3(20, -20, 0)).norm() < 1e-12);
    QVERIFY((ends("f").second - Vec3(20, -20, 0)).norm() < 1e-12);
    QCOMPARE(ends("g").second, Vec3(70, -60, 0));  // the nested viewport scales its viewBox 10×
}

void TestSvgImport::shapesBecomeExactOrCloseCurves()
{
    const io::ImportedDrawing d = read(document(
        "<line id=\"line\" x1=\"1\" y1=\"2\" x2=\"4\" y2=\"8\"/>"
        "<polyline id=\"polyline\" points=\"0,0 10,0 10,10\"/>"
        "<polygon id=\"polygon\" points=\"0 0 10 0 10 10\"/>"
        "<rect id=\"rect\" x=\"1\" y=\"2\" width=\"30\" height=\"20\"/>"
        "<rect id=\"rounded\" x=\"0\" y=\"0\" width=\"30\" height=\"20\" rx=\"5\"/>"
        "<circle id=\"circle\" cx=\"50\" cy=\"50\" r=\"20\"/>"
        "<ellipse id=\"ellipse\" cx=\"10\" cy=\"10\" rx=\"8\" ry=\"4\"/>"
        "<path id=\"quadratic\" d=\"M 0 0 Q 10 10 20 0\"/>"
        "<rect id=\"empty\" width=\"0\" height=\"10\"/>"));
    QCOMPARE(d.curves.size(), std::size_t(8));  // the empty rect draws nothing
    const model::CurveData* line = named(d, QStringLiteral("line"));
    QVERIFY(line);
    QCOMPARE(line->spec.points, (std::vector<Vec3>{{1, -2, 0}, {2, -4, 0}, {3, -6, 0}, {4, -8, 0}}));
    QCOMPARE(named(d, QStringLiteral("polyline"))->spec.points.size(), std::size_t(7));
    QVERIFY(!named(d, QStringLiteral("polyline"))->spec.closed);
    QCOMPARE(named(d, QStringLiteral("polygon"))->spec.points.size(), std::size_t(9));
    QVERIFY(named(d, QStringLiteral("polygon"))->spec.closed);
    const model::CurveData* rect = named(d, QStringLiteral("rect"));
    QVERIFY(rect->spec.closed);
    QCOMPARE(rect->spec.points.size(), std::size_t(12));
    QCOMPARE(rect->spec.points[6], Vec3(31, -22, 0));
    // a rounded corner is a quarter ellipse: anchors exactly where the sides end
    const model::CurveData* rounded = named(d, QStringLiteral("rounded"));
    QVERIFY(rounded->spec.closed);
    QCOMPARE(rounded->spec.points.front(), Vec3(5, 0, 0));
    QVERIFY(std::find(rounded->spec.points.begin(), rounded->spec.points.end(), Vec3(30, -5, 0)) != rounded->spec.points.end());
    // arcs within 1e-9 of the drawing's size (the viewBox's diagonal, 141)
    const model::CurveData* circle = named(d, QStringLiteral("circle"));
    QVERIFY(circle->spec.closed);
    QCOMPARE(circle->spec.points.front(), Vec3(70, -50, 0));
    QVERIFY2(offCircle(*circle, Vec3(50, -50, 0), 20) <= 1e-9 * std::hypot(100, 100), qPrintable(QString::number(offCircle(*circle, Vec3(50, -50, 0), 20))));
    QVERIFY(circle->spec.points.size() > 12);  // more than four pieces are needed for 1e-9
    QVERIFY(!circle->spec.nodes.empty());
    QCOMPARE(engine::nodeTypeAt(circle->spec, 3), engine::NodeType::Symmetric);  // equal pieces
    const model::CurveData* ellipse = named(d, QStringLiteral("ellipse"));
    QCOMPARE(ellipse->spec.points.front(), Vec3(18, -10, 0));
    QVERIFY(noteContaining(d, QStringLiteral("elements with arcs: 3)")));
    QCOMPARE(noteContaining(d, QStringLiteral("elliptical arcs"))->kind, io::ImportNote::Kind::Approximated);
    // a quadratic raised exactly: controls at 2/3 towards its control point
    const model::CurveData* q = named(d, QStringLiteral("quadratic"));
    QVERIFY((q->spec.points[1] - Vec3(20.0 / 3.0, -20.0 / 3.0, 0)).norm() < 1e-14);
}

void TestSvgImport::useOfSymbolsAndElements()
{
    const io::ImportedDrawing d = read(document(
        "<defs><path id=\"dash\" d=\"M 0 0 L 1 0\" stroke=\"red\"/>"
        "<symbol id=\"mark\" viewBox=\"0 0 10 10\"><path id=\"mark-line\" d=\"M 0 0 L 10 10\"/></symbol></defs>"
        "<use xlink:href=\"#dash\" x=\"5\" y=\"5\"/>"
        "<use href=\"#mark\" x=\"20\" y=\"0\" width=\"5\" height=\"5\"/>"
        "<use xlink:href=\"#nowhere\"/>"
        "<g id=\"loop\"><use xlink:href=\"#loop\"/></g>"));
    QCOMPARE(d.curves.size(), std::size_t(2));  // defs draw nothing themselves
    const model::CurveData* dash = named(d, QStringLiteral("dash"));
    QVERIFY(dash);
    QCOMPARE(dash->spec.points.back(), Vec3(6, -5, 0));
    QCOMPARE(dash->style.color, QColor(Qt::red));
    const model::CurveData* mark = named(d, QStringLiteral("mark-line"));
    QVERIFY(mark);
    QCOMPARE(mark->spec.points.back(), Vec3(25, -5, 0));  // the symbol's viewBox into 5 × 5
    const io::ImportNote* missing = noteContaining(d, QStringLiteral("\"#nowhere\" names no element"));
    QVERIFY(missing);
    QCOMPARE(missing->kind, io::ImportNote::Kind::Error);
    QVERIFY(noteContaining(d, QStringLiteral("uses itself")));
}

void TestSvgImport::styleColoursAndWidths_data()
{
    QTest::addColumn<QByteArray>("element");
    QTest::addColumn<QColor>("color");
    QTest::addColumn<double>("width");
    const double none = model::CurveStyle().width;
    QTest::newRow("attributes") << QByteArray("<path stroke=\"#ff8000\" stroke-width=\"2\" d=\"M0 0 L1 1\"/>") << QColor(255, 128, 0) << 2.0;
    QTest::newRow("style wins") << QByteArray("<path stroke=\"red\" style=\"stroke: #00ff00 ; stroke-width:3px\" d=\"M0 0 L1 1\"/>")
                                << QColor(0, 255, 0) << 3.0;
    QTest::newRow("short hex") << QByteArray("<path stroke=\"#0f0\" d=\"M0 0 L1 1\"/>") << QColor(0, 255, 0) << 1.0;
    QTest::newRow("hex with alpha") << QByteArray("<path stroke=\"#11223380\" d=\"M0 0 L1 1\"/>") << QColor(0x11, 0x22, 0x33) << 1.0;
    QTest::newRow("keyword") << QByteArray("<path stroke=\"SteelBlue\" d=\"M0 0 L1 1\"/>") << QColor(70, 130, 180) << 1.0;
    QTest::newRow("rgb") << QByteArray("<path stroke=\"rgb(10, 20, 30)\" d=\"M0 0 L1 1\"/>") << QColor(10, 20, 30) << 1.0;
    QTest::newRow("rgb percent") << QByteArray("<path stroke=\"rgb(100%,0%,0%)\" d=\"M0 0 L1 1\"/>") << QColor(255, 0, 0) << 1.0;
    QTest::newRow("rgb percent, as poppler writes") << QByteArray("<path stroke=\"rgb(17.254639%,62.744141%,17.254639%)\" d=\"M0 0 L1 1\"/>")
                                                     << QColor(0x2c, 0xa0, 0x2c) << 1.0;
    QTest::newRow("rgba spaces") << QByteArray("<path stroke=\"rgba(0 0 255 / 50%)\" d=\"M0 0 L1 1\"/>") << QColor(0, 0, 255) << 1.0;
    QTest::newRow("hsl") << QByteArray("<path stroke=\"hsl(120, 100%, 50%)\" d=\"M0 0 L1 1\"/>") << QColor(0, 255, 0) << 1.0;
    QTest::newRow("inherited") << QByteArray("<g stroke=\"blue\" stroke-width=\"0.5\"><path d=\"M0 0 L1 1\"/></g>") << QColor(0, 0, 255) << 0.5;
    QTest::newRow("inherit keyword") << QByteArray("<g stroke=\"blue\"><path stroke=\"inherit\" d=\"M0 0 L1 1\"/></g>") << QColor(0, 0, 255) << 1.0;
    QTest::newRow("currentColor") << QByteArray("<g color=\"#123456\"><path stroke=\"currentColor\" d=\"M0 0 L1 1\"/></g>")
                                  << QColor(0x12, 0x34, 0x56) << 1.0;
    QTest::newRow("gradient fallback") << QByteArray("<path stroke=\"url(#g) #abcdef\" d=\"M0 0 L1 1\"/>") << QColor(0xab, 0xcd, 0xef) << 1.0;
    QTest::newRow("fill when no stroke") << QByteArray("<path fill=\"#808000\" d=\"M0 0 L1 1\"/>") << QColor(0x80, 0x80, 0) << none;
    QTest::newRow("default fill is black") << QByteArray("<path d=\"M0 0 L1 1\"/>") << QColor(0, 0, 0) << none;
    QTest::newRow("width scaled by transform") << QByteArray("<path transform=\"scale(4)\" stroke=\"red\" stroke-width=\"0.5\" d=\"M0 0 L1 1\"/>")
                                               << QColor(255, 0, 0) << 2.0;
    QTest::newRow("width in mm") << QByteArray("<path stroke=\"red\" stroke-width=\"1mm\" d=\"M0 0 L1 1\"/>") << QColor(255, 0, 0) << 96.0 / 25.4;
}

void TestSvgImport::styleColoursAndWidths()
{
    QFETCH(QByteArray, element);
    QFETCH(QColor, color);
    QFETCH(double, width);
    const io::ImportedDrawing d = read(document(element));  // 1 user unit = 1 mm
    QCOMPARE(d.curves.size(), std::size_t(1));
    QCOMPARE(d.curves[0].style.color, color);
    QCOMPARE(d.curves[0].style.color.name(QColor::HexRgb), color.name(QColor::HexRgb));
    QCOMPARE(d.curves[0].style.color.rgba64(), QColor(color.rgb()).rgba64());  // 8 bits a channel: saved as #rrggbb
    QVERIFY2(std::abs(d.curves[0].style.width - width) < 1e-12, qPrintable(QString::number(d.curves[0].style.width)));
    QVERIFY2(d.notes.empty(), qPrintable(d.notes.empty() ? QString() : d.notes.front().text()));
}

void TestSvgImport::hiddenLockedAndNodeTypes()
{
    const io::ImportedDrawing d = read(document(
        "<g style=\"display:none\"><path id=\"hidden\" d=\"M0 0 L1 1\"/></g>"
        "<g visibility=\"hidden\"><path id=\"invisible\" d=\"M0 0 L1 1\"/><path id=\"shown\" visibility=\"visible\" d=\"M0 0 L1 1\"/></g>"
        "<g sodipodi:insensitive=\"true\" xmlns:sodipodi=\"http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd\">"
        "<path id=\"locked\" d=\"M0 0 L1 1\"/></g>"
        "<path id=\"typed\" xmlns:sodipodi=\"http://sodipodi.sourceforge.net/DTD/sodipodi-0.dtd\" sodipodi:nodetypes=\"czscc\" "
        "d=\"M 0 0 C 1 1 2 1 3 0 C 4 -1 5 -1 6 0 C 7 1 8 1 9 0 L 10 0\"/>"
        "<path id=\"two parts\" d=\"M 0 0 L 1 0 M 5 5 L 6 6 Z\"/>"));
    QVERIFY(!named(d, QStringLiteral("hidden"))->visible);
    QVERIFY(!named(d, QStringLiteral("invisible"))->visible);
    QVERIFY(named(d, QStringLiteral("shown"))->visible);
    QVERIFY(named(d, QStringLiteral("locked"))->locked);
    QVERIFY(!named(d, QStringLiteral("shown"))->locked);
    const model::CurveData* typed = named(d, QStringLiteral("typed"));
    QCOMPARE(typed->spec.nodes, (std::vector<engine::NodeType>{engine::NodeType::Corner, engine::NodeType::Symmetric,
                                                               engine::NodeType::Smooth, engine::NodeType::Corner, engine::NodeType::Corner}));
    QCOMPARE(typed->spec.nodes.size(), std::size_t(5));
    QCOMPARE(engine::nodeTypeAt(typed->spec, 3), engine::NodeType::Symmetric);
    QCOMPARE(engine::nodeTypeAt(typed->spec, 6), engine::NodeType::Smooth);
    QVERIFY(named(d, QStringLiteral("two parts")));
    QVERIFY(named(d, QStringLiteral("two parts 2")));
    QVERIFY(named(d, QStringLiteral("two parts 2"))->spec.closed);
}

void TestSvgImport::inkscapeFilesArriveAtTrueSize()
{
    const QDir dir(QStringLiteral(CURVES_TEST_DATA "/svg/inkscape"));
    for (const QString& file : {QStringLiteral("a4-inkscape.svg"), QStringLiteral("a4-paths.svg")}) {
        auto r = io::importSvgFile(dir.filePath(file));
        QVERIFY2(std::holds_alternative<io::ImportedDrawing>(r), qPrintable(file));
        const io::ImportedDrawing& d = std::get<io::ImportedDrawing>(r);
        QCOMPARE(d.units, model::Units::Millimetres);
        const model::CurveData* line = named(d, QStringLiteral("line100"));
        QVERIFY2(line, qPrintable(file));
        QCOMPARE((line->spec.points.back() - line->spec.points.front()).norm(), 100.0);
        QCOMPARE(line->spec.points.front(), Vec3(10, -20, 0));  // the layer's translate
        QCOMPARE(line->style.color, QColor(255, 0, 0));
        QCOMPARE(line->style.width, 0.5);
        const model::CurveData* ring = named(d, QStringLiteral("ring"));
        QVERIFY(ring);
        QVERIFY(offCircle(*ring, Vec3(110, -80, 0), 20) <= 1e-9 * std::hypot(210, 297));
        const model::CurveData* box = named(d, QStringLiteral("box"));
        QVERIFY(box && box->spec.closed);
        QCOMPARE(box->style.color, QColor(0, 0xaa, 0));
        QVERIFY(named(d, QStringLiteral("triangle")) && named(d, QStringLiteral("triangle"))->spec.closed);
        QCOMPARE(named(d, QStringLiteral("triangle"))->style.color, QColor(0x80, 0x40, 0x80));
        QVERIFY(named(d, QStringLiteral("zigzag")));
        QVERIFY(named(d, QStringLiteral("curvy")));
        QCOMPARE(named(d, QStringLiteral("oval"))->style.color, QColor(200, 100, 0));
        // rotate(90 105 148.5) scale(0.5): 40 × 0.5 = 20 mm long, turned to run down the page
        const model::CurveData* turned = named(d, QStringLiteral("turned-line"));
        QVERIFY(turned);
        QVERIFY((turned->spec.points.front() - Vec3(253.5, -43.5, 0)).norm() < 1e-12);
        QVERIFY((turned->spec.points.back() - Vec3(253.5, -63.5, 0)).norm() < 1e-12);
        QCOMPARE(turned->style.width, 1.0);
        const model::CurveData* tick = named(d, QStringLiteral("tick-path"));
        QVERIFY2(tick, qPrintable(file));
        QCOMPARE((tick->spec.points.back() - tick->spec.points.front()).norm(), 20.0);  // the symbol's 10 into 20 × 20
        QVERIFY(!named(d, QStringLiteral("hidden-line"))->visible);
        const io::ImportNote* text = noteContaining(d, QStringLiteral("<text id=\"caption\">: text is not imported"));
        QVERIFY2(text, qPrintable(file));
        QCOMPARE(text->kind, io::ImportNote::Kind::Skipped);
        QVERIFY(!d.firstError());
    }
    // Inkscape's own SVG keeps its layers' attributes and node types
    const io::ImportedDrawing d = std::get<io::ImportedDrawing>(io::importSvgFile(dir.filePath(QStringLiteral("a4-inkscape.svg"))));
    QVERIFY(named(d, QStringLiteral("locked-line"))->locked);
    QCOMPARE(engine::nodeTypeAt(named(d, QStringLiteral("wave"))->spec, 3), engine::NodeType::Smooth);
    QCOMPARE(engine::nodeTypeAt(named(d, QStringLiteral("wave"))->spec, 0), engine::NodeType::Corner);
    // a page whose user unit is a quarter millimetre
    const io::ImportedDrawing scaled =
        std::get<io::ImportedDrawing>(io::importSvgFile(dir.filePath(QStringLiteral("scaled-inkscape.svg"))));
    QCOMPARE(named(scaled, QStringLiteral("across"))->spec.points.back(), Vec3(100, -25, 0));
    QCOMPARE(named(scaled, QStringLiteral("diagonal"))->style.width, 1.0);
}

void TestSvgImport::qtSvgGeneratorOutputReads()
{
    QBuffer buffer;
    QSvgGenerator generator;
    generator.setOutputDevice(&buffer);
    generator.setSize(QSize(200, 100));
    generator.setViewBox(QRectF(0, 0, 200, 100));
    generator.setResolution(96);
    QPainterPath path;
    path.moveTo(10, 10);
    path.cubicTo(50, 0, 80, 90, 150, 50);
    path.lineTo(190, 90);
    {
        QPainter painter(&generator);
        painter.translate(5, 5);
        painter.setPen(QPen(QColor(0x33, 0x66, 0x99), 3));
        painter.drawPath(path);
    }
    const io::ImportedDrawing d = read(buffer.data(), model::Units::Pixels);
    QCOMPARE(d.curves.size(), std::size_t(1));
    const std::vector<Vec3>& p = d.curves[0].spec.points;
    QCOMPARE(p.size(), std::size_t(7));
    // Qt writes the size rounded ("52.9167mm" for 200 px): within that rounding (1.3e-6) of true size
    QVERIFY((p.front() - Vec3(15, -15, 0)).norm() < 5e-4);
    QVERIFY2((p[3] - Vec3(155, -55, 0)).norm() < 5e-4, qPrintable(QStringLiteral("%1 %2").arg(p[3].x(), 0, 'g', 17).arg(p[3].y(), 0, 'g', 17)));
    QVERIFY((p.back() - Vec3(195, -95, 0)).norm() < 5e-4);
    QVERIFY(std::abs(d.curves[0].style.width - 3) < 1e-5);
    QCOMPARE(d.curves[0].style.color, QColor(0x33, 0x66, 0x99));
}

void TestSvgImport::notesNameThePlace()
{
    const io::ImportedDrawing d = read(document("\n<text id=\"t\">hi</text>\n<image/>\n<path id=\"bad\" d=\"M 0 0 L 5 5 L x\"/>\n"
                                                "<path d=\"M 0 0 L 1 1\" transform=\"spin(3)\"/>\n<style>.a{stroke:red}</style>\n<blink/>\n"
                                                "<path d=\"M 0 0 L 1 1\" stroke=\"chartreuse-ish\"/>\n"
                                                "<polyline points=\"0 0 1 1 2\"/>\n"));
    const auto note = [&](const char* text) {
        const io::ImportNote* n = noteContaining(d, QLatin1String(text));
        return n ? n->text() : QStringLiteral("(none)");
    };
    QCOMPARE(note("text"), QStringLiteral("line 2, <text id=\"t\">: text is not imported (in Inkscape, Path ▸ Object to Path makes it paths)"));
    QCOMPARE(note("image"), QStringLiteral("line 3, <image>: a <image> draws no curves and is not imported"));
    QCOMPARE(note("bad"), QStringLiteral("line 4, <path id=\"bad\">: d at offset 14: expected a number, got \"x\"; drawn up to there"));
    QCOMPARE(note("spin"), QStringLiteral("line 5, <path>: transform: cannot read \"spin(3)\"; the element is left out"));
    QCOMPARE(note("style"), QStringLiteral("line 6, <style>: style sheets are not read: colours and widths set there are not imported"));
    QCOMPARE(note("blink"), QStringLiteral("line 7, <blink>: <blink> is not an element the importer knows; it is left out"));
    QCOMPARE(note("chartreuse"), QStringLiteral("line 8, <path>: cannot read the colour \"chartreuse-ish\"; the default is used"));
    QCOMPARE(note("odd"), QStringLiteral("line 9, <polyline>: points: an odd count of numbers (5); the last is left out; drawn up to there"));
    const model::CurveData* bad = named(d, QStringLiteral("bad"));
    QVERIFY(bad);  // drawn up to the error, as SVG renders it
    // what a project cannot hold is brought within its limits, and said
    const QByteArray longName = QByteArray("🍃").repeated(600);
    const io::ImportedDrawing wide =
        read(document("<path stroke=\"red\" stroke-width=\"1e48\" d=\"M0 0 L1 1\"><title>" + longName + "</title></path>"));
    QCOMPARE(wide.curves.size(), std::size_t(1));
    QCOMPARE(wide.curves[0].style.width, 1000.0);
    QCOMPARE(wide.curves[0].name, QString::fromUtf8(QByteArray("🍃").repeated(500)));  // 1000 UTF-16 units, no half character
    QVERIFY(noteContaining(wide, QStringLiteral("stroke widths over 1000 mm are drawn 1000 wide (curves: 1)")));
    QVERIFY(noteContaining(wide, QStringLiteral("names longer than 1000 characters are cut")));
    QCOMPARE(bad->spec.points.back(), Vec3(5, -5, 0));
    QCOMPARE(d.firstError()->text(), note("bad"));
}

void TestSvgImport::badDocumentsAreRefused()
{
    QCOMPARE(error("<svg xmlns=\"http://www.w3.org/2000/svg\">\n<path d=\"M0 0\">\n</svg>"),
             QStringLiteral("bad.svg: line 3, column 6: Opening and ending tag mismatch."));
    QCOMPARE(error("<html/>"), QStringLiteral("bad.svg: no SVG document: the root element is not <svg>"));
    QCOMPARE(error(""), QStringLiteral("bad.svg: the file is empty"));
    QCOMPARE(error(document("<path d=\"M 0 0 L 1 1 L 2 2\"/><path id=\"p\" d=\"M 0 0 L 1 1\"/>"), 8),
             QStringLiteral("bad.svg: line 1, <path id=\"p\">: more than the limit of 8 points"));
    // uses of uses of uses: a billion elements from a small file
    QByteArray bomb = "<defs><path id=\"u0\" d=\"M0 0 L1 1\"/>";
    for (int level = 1; level <= 9; ++level) {
        bomb += "<g id=\"u" + QByteArray::number(level) + "\">";
        for (int k = 0; k < 10; ++k)
            bomb += "<use xlink:href=\"#u" + QByteArray::number(level - 1) + "\"/>";
        bomb += "</g>";
    }
    bomb += "</defs><use xlink:href=\"#u9\"/>";
    QCOMPARE(error(document(bomb), 10'000'000, 5000), QStringLiteral("bad.svg: line 1, <path id=\"u0\">: the file draws more than 5000 elements (counting each use)"));
    QByteArray deep = "<svg xmlns=\"http://www.w3.org/2000/svg\">" + QByteArray("<g>").repeated(300) + QByteArray("</g>").repeated(300) + "</svg>";
    QCOMPARE(error(deep), QStringLiteral("bad.svg: line 1: elements nested deeper than 256"));
    const QString missing = QDir::temp().filePath(QStringLiteral("no-such-file.svg"));
    auto r = io::importSvgFile(missing);
    QVERIFY(std::get<io::Error>(r).text().startsWith(QStringLiteral("no-such-file.svg: cannot open")));
}

// Every file of the bad-svg corpus gives the message expected.tsv names: the refusal, or the first
// part it has wrong (what --import stops with).
void TestSvgImport::corpusOfBadFiles()
{
    const auto cases = test::badFiles(QStringLiteral("bad-svg"));
    QVERIFY(cases.size() >= 7);
    for (const auto& [file, expected] : cases) {
        auto r = io::importSvgFile(QStringLiteral(CURVES_TEST_DATA "/bad-svg/") + file);
        QString message;
        if (const auto* e = std::get_if<io::Error>(&r))
            message = e->location.isEmpty() ? e->message : e->location + QStringLiteral(": ") + e->message;
        else if (const io::ImportNote* n = std::get<io::ImportedDrawing>(r).firstError())
            message = n->text();
        QVERIFY2(message == expected, qPrintable(file + QStringLiteral(": ") + message));
    }
}

QTEST_MAIN(TestSvgImport)
#include "tst_svg_import.moc"
