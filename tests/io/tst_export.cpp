// Every export format round-trips through an independent reader, against the engine's geometry:
//  - SVG parsed back (QXmlStreamReader): path commands reproduce the Bézier control points to 1e-9
//    in document units, width/height carry the units and match the viewBox; it is valid SVG 1.1
//    (xmllint against the W3C DTD); rendered by librsvg
//    (rsvg-convert) it matches the program's own PNG pixel by pixel within a small tolerance;
//  - PDF: pdfinfo reports the requested page size; pdftoppm's rendering has the curve where it
//    belongs at true scale;
//  - DXF: read back with ezdxf: entity count, control points to 1e-9, knots, a clean audit;
//  - PNG: size and DPI metadata, the drawing where the curves are, transparent or white.
// The tools come from Debian packages that .ci/install-deps installs; a missing tool fails.

#include "engine/piecewise_curve.h"
#include "io/dxf_writer.h"
#include "io/exporter.h"
#include "io/painted_drawing.h"
#include "io/project_file.h"
#include "io/project_writer.h"

#include <QFile>
#include <QImage>
#include <QImageReader>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QProcess>
#include <QRegularExpression>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QSet>
#include <QTest>
#include <QXmlStreamReader>

using namespace curves;
using engine::Vec3;

namespace {

model::Project sampleProject()
{
    model::Project p;
    p.title = QStringLiteral("Export test");
    auto add = [&](engine::CurveKind kind, std::vector<Vec3> points, const QColor& color, bool closed = false) {
        model::CurveData c;
        c.name = QStringLiteral("Curve %1").arg(p.curves.size() + 1);
        c.spec.kind = kind;
        c.spec.closed = closed;
        c.spec.points = std::move(points);
        c.style = {color, 0.6};
        p.curves.push_back(c);
    };
    add(engine::CurveKind::Natural, {Vec3(0, 0, 0), Vec3(20, 30, 0), Vec3(45, 10, 0), Vec3(70, 35, 0)}, QColor(0x1f, 0x77, 0xb4));
    add(engine::CurveKind::Bezier, {Vec3(10, -10, 0), Vec3(30, -30, 0), Vec3(50, 5, 0), Vec3(75, -15, 0)}, QColor(0xd6, 0x27, 0x28));
    add(engine::CurveKind::CatmullRom, {Vec3(5, 40, 0), Vec3(30, 55, 0), Vec3(60, 45, 0)}, QColor(0x2c, 0xa0, 0x2c), true);
    return p;
}

std::vector<engine::CubicBezier> engineBezier(const model::CurveData& c)
{
    return std::get<engine::PiecewiseCurve>(engine::PiecewiseCurve::build(c.spec)).bezier();
}

QByteArray exported(const model::Project& p, io::ExportFormat f, const io::ExportOptions& o = {})
{
    auto r = io::exportBytes(io::collectDrawing(p, o), f, o, QStringLiteral("test"));
    if (const auto* e = std::get_if<io::Error>(&r)) {
        QTest::qFail(qPrintable(e->text()), __FILE__, __LINE__);
        return {};
    }
    return std::get<QByteArray>(r);
}

QString tool(const QString& name, const char* package)
{
    const QString path = QStandardPaths::findExecutable(name);
    if (path.isEmpty())
        QTest::qFail(qPrintable(QStringLiteral("%1 is missing (Debian: %2); .ci/install-deps installs it").arg(name, QLatin1String(package))),
                     __FILE__, __LINE__);
    return path;
}

QByteArray run(const QString& program, const QStringList& args, int* exitCode = nullptr)
{
    QProcess p;
    p.start(program, args);
    p.waitForFinished(60000);
    if (exitCode)
        *exitCode = p.exitCode();
    return p.readAllStandardOutput() + p.readAllStandardError();
}

bool write(const QString& path, const QByteArray& data)
{
    QFile f(path);
    return f.open(QIODevice::WriteOnly) && f.write(data) == data.size();
}

// pdfinfo's page size, within one point of width x height (points).
bool pageSizeIs(const QString& pdf, double width, double height)
{
    const QByteArray info = run(tool(QStringLiteral("pdfinfo"), "poppler-utils"), {pdf});
    const auto m = QRegularExpression(QStringLiteral("Page size:\\s+([\\d.]+) x ([\\d.]+) pts")).match(QString::fromLatin1(info));
    const bool ok = m.hasMatch() && std::abs(m.captured(1).toDouble() - width) <= 1.0 && std::abs(m.captured(2).toDouble() - height) <= 1.0;
    if (!ok)
        qWarning("pdfinfo: %s", info.constData());
    return ok;
}

// The points of each SVG path's M and C commands, in document orientation (y up), or nothing
// (and a failure) if a path has other commands than M, C and a closing Z.
std::vector<std::vector<QPointF>> svgPathPoints(const QByteArray& svg)
{
    QXmlStreamReader xml(svg);
    std::vector<std::vector<QPointF>> paths;
    while (!xml.atEnd())
        if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("path")) {
            QStringList tokens = xml.attributes().value(QLatin1String("d")).toString().split(QLatin1Char(' '), Qt::SkipEmptyParts);
            std::vector<QPointF> points;
            while (tokens.size() >= 3 && (tokens.front() == QLatin1String("M") || tokens.front() == QLatin1String("C"))) {
                const int n = tokens.front() == QLatin1String("M") ? 1 : 3;
                for (int k = 0; k < n; ++k)
                    points.emplace_back(tokens[1 + 2 * k].toDouble(), -tokens[2 + 2 * k].toDouble());
                tokens = tokens.mid(1 + 2 * n);
            }
            if (!(tokens.isEmpty() || tokens == QStringList{QStringLiteral("Z")}))
                QTest::qFail("an SVG path has an unexpected command", __FILE__, __LINE__);
            paths.push_back(std::move(points));
        }
    return paths;
}

// A pixel is "ink" where it is clearly darker than white.
bool ink(QRgb c)
{
    return qAlpha(c) > 128 && qGray(c) < 200;
}

}  // namespace

class Export final : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir;

private slots:
    void svgPathsReproduceTheEngineBezierPoints()
    {
        const model::Project p = sampleProject();
        const QByteArray svg = exported(p, io::ExportFormat::Svg);
        QXmlStreamReader xml(svg);
        std::vector<QString> paths;
        QString width, height, viewBox;
        while (!xml.atEnd()) {
            if (xml.readNext() != QXmlStreamReader::StartElement)
                continue;
            if (xml.name() == QLatin1String("svg")) {
                width = xml.attributes().value(QLatin1String("width")).toString();
                height = xml.attributes().value(QLatin1String("height")).toString();
                viewBox = xml.attributes().value(QLatin1String("viewBox")).toString();
            } else if (xml.name() == QLatin1String("path")) {
                paths.push_back(xml.attributes().value(QLatin1String("d")).toString());
            }
        }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QVERIFY(width.endsWith(QLatin1String("mm")) && height.endsWith(QLatin1String("mm")));
        const QStringList box = viewBox.split(QLatin1Char(' '));
        QCOMPARE(box.size(), 4);
        QCOMPARE(box[2].toDouble(), width.chopped(2).toDouble());
        QCOMPARE(box[3].toDouble(), height.chopped(2).toDouble());
        QCOMPARE(paths.size(), p.curves.size());
        for (std::size_t i = 0; i < paths.size(); ++i) {
            const auto pieces = engineBezier(p.curves[i]);
            QStringList tokens = paths[i].split(QLatin1Char(' '), Qt::SkipEmptyParts);
            QCOMPARE(tokens.takeFirst(), QStringLiteral("M"));
            std::vector<Vec3> points{Vec3(tokens[0].toDouble(), -tokens[1].toDouble(), 0)};
            tokens = tokens.mid(2);
            while (!tokens.isEmpty() && tokens.front() == QLatin1String("C")) {
                for (int k = 0; k < 3; ++k)
                    points.push_back(Vec3(tokens[1 + 2 * k].toDouble(), -tokens[2 + 2 * k].toDouble(), 0));
                tokens = tokens.mid(7);
            }
            QCOMPARE(tokens.isEmpty() ? QString() : tokens.front(), p.curves[i].spec.closed ? QStringLiteral("Z") : QString());
            QCOMPARE(points.size(), 3 * pieces.size() + 1);
            for (std::size_t s = 0; s < pieces.size(); ++s) {
                QVERIFY((points[3 * s] - pieces[s].p0).norm() <= 1e-9);
                QVERIFY((points[3 * s + 1] - pieces[s].c1).norm() <= 1e-9);
                QVERIFY((points[3 * s + 2] - pieces[s].c2).norm() <= 1e-9);
                QVERIFY((points[3 * s + 3] - pieces[s].p3).norm() <= 1e-9);
            }
        }
        io::ExportOptions withControls;
        withControls.controlPoints = true;
        QVERIFY(exported(p, io::ExportFormat::Svg, withControls).contains("<g id=\"control-points\""));
    }

    // The helix seen from the front and in isometric: each path point is the stated projection
    // of the engine's Bézier point (front: (x, z); iso: ((x + y)/sqrt 2, (-x + y + 2z)/sqrt 6), as
    // docs/views.md states it), to 1e-9, and the viewBox holds the projected drawing.
    void svgOfAViewIsTheExactProjectionOfTheEngineBezier()
    {
        auto loaded = io::loadProject(QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/helix.curves"));
        QVERIFY(std::holds_alternative<io::LoadedProject>(loaded));
        const model::Project p = std::get<io::LoadedProject>(loaded).project;
        const auto pieces = engineBezier(p.curves.front());
        const std::pair<engine::StandardView, QPointF (*)(const Vec3&)> views[] = {
            {engine::StandardView::Front, [](const Vec3& q) { return QPointF(q.x(), q.z()); }},
            {engine::StandardView::Right, [](const Vec3& q) { return QPointF(q.y(), q.z()); }},
            {engine::StandardView::Iso, [](const Vec3& q) {
                 return QPointF((q.x() + q.y()) / std::sqrt(2.0), (-q.x() + q.y() + 2 * q.z()) / std::sqrt(6.0));
             }},
        };
        for (const auto& [view, project] : views) {
            io::ExportOptions o;
            o.view = view;
            const QByteArray svg = exported(p, io::ExportFormat::Svg, o);
            QVERIFY(svg.contains("<desc>"));
            const auto paths = svgPathPoints(svg);
            QCOMPARE(paths.size(), std::size_t(1));
            const std::vector<QPointF>& points = paths.front();
            QCOMPARE(points.size(), 3 * pieces.size() + 1);
            double worst = 0.0;
            for (std::size_t s = 0; s < pieces.size(); ++s) {
                const Vec3 expected[] = {pieces[s].p0, pieces[s].c1, pieces[s].c2, pieces[s].p3};
                for (int k = 0; k < 4; ++k) {
                    const QPointF d = points[3 * s + std::size_t(k)] - project(expected[k]);
                    worst = std::max(worst, std::hypot(d.x(), d.y()));
                }
            }
            QVERIFY2(worst <= 1e-9, qPrintable(QStringLiteral("%1: %2").arg(io::viewDisplayName(view)).arg(worst)));
            const io::Drawing d = io::collectDrawing(p, o);
            for (std::size_t k = 0; k < points.size(); k += 3) {  // the on-curve points; controls may stand outside
                const QPointF q = points[k];
                QVERIFY(q.x() >= d.minX && q.x() <= d.maxX && q.y() >= d.minY - 1e-9 && q.y() <= d.maxY + 1e-9);
            }
        }
        // the top view draws x and y, as always, with no note of a view
        const QByteArray top = exported(p, io::ExportFormat::Svg);
        QVERIFY(!top.contains("<desc>"));
        QCOMPARE(svgPathPoints(top).front().front(), QPointF(pieces.front().p0.x(), pieces.front().p0.y()));
    }

    // DXF keeps the true 3-D curves whatever view is asked for.
    void dxfIgnoresTheView()
    {
        auto loaded = io::loadProject(QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/helix.curves"));
        QVERIFY(std::holds_alternative<io::LoadedProject>(loaded));
        const model::Project& p = std::get<io::LoadedProject>(loaded).project;
        io::ExportOptions front;
        front.view = engine::StandardView::Front;
        const auto a = io::exportedBytes(p, dir.filePath(QStringLiteral("a.dxf")), front);
        const auto b = io::exportedBytes(p, dir.filePath(QStringLiteral("a.dxf")), io::ExportOptions{});
        QVERIFY(std::holds_alternative<QByteArray>(a));
        QCOMPARE(std::get<QByteArray>(a), std::get<QByteArray>(b));
    }

    // Streamed to the file, an export is the same bytes as in memory; every SPLINE of a piece has
    // its own handle (the first is written by dxflib, the others from its lines); the dimension
    // style refers to the text style's handle (dxflib records it only for "Standard").
    void streamedExportsEqualTheirBytes()
    {
        const model::Project p = sampleProject();
        for (const QString& name : {QStringLiteral("s.svg"), QStringLiteral("s.dxf"), QStringLiteral("s.pdf")}) {
            const QString path = dir.filePath(name);
            QVERIFY(!io::exportDrawing(p, path, io::ExportOptions{}));
            QFile f(path);
            QVERIFY(f.open(QIODevice::ReadOnly));
            const auto bytes = io::exportedBytes(p, path + QStringLiteral(".again.") + QFileInfo(path).suffix(), io::ExportOptions{});
            QVERIFY(std::holds_alternative<QByteArray>(bytes));
            QCOMPARE(f.readAll(), std::get<QByteArray>(bytes));
        }
        const QByteArray dxf = exported(p, io::ExportFormat::Dxf);
        const QList<QByteArray> lines = dxf.split('\n');
        QSet<QByteArray> handles;
        int splines = 0;
        QByteArray styleHandle, dimStyleReference;
        for (qsizetype i = 0; i + 3 < lines.size(); i += 2) {
            if (lines[i].trimmed() == "0" && lines[i + 2].trimmed() == "5") {
                QVERIFY2(!handles.contains(lines[i + 3]), lines[i + 3].constData());
                handles.insert(lines[i + 3]);
                splines += lines[i + 1] == "SPLINE" ? 1 : 0;
                if (lines[i + 1] == "STYLE")  // the record (the table is a TABLE named STYLE)
                    styleHandle = lines[i + 3];
            }
            if (lines[i].trimmed() == "340" && dimStyleReference.isNull())
                dimStyleReference = lines[i + 1];
        }
        QVERIFY(splines > 3);
        QCOMPARE(dimStyleReference, styleHandle);
    }

    void svgIsValidAndRendersLikeTheProgramsOwnPng()
    {
        const model::Project p = sampleProject();
        const QString svgPath = dir.filePath(QStringLiteral("drawing.svg")), rsvgPng = dir.filePath(QStringLiteral("rsvg.png"));
        QVERIFY(write(svgPath, exported(p, io::ExportFormat::Svg)));
        // valid SVG 1.1: against the W3C DTD, with and without the control points layer
        const QString xmllint = tool(QStringLiteral("xmllint"), "libxml2-utils");
        const QString dtd = QStringLiteral("/usr/share/xml/w3c-sgml-lib/schema/dtd/REC-SVG11-20110816/svg11.dtd");
        QVERIFY2(QFile::exists(dtd), "the SVG 1.1 DTD is missing (Debian: w3c-sgml-lib)");
        io::ExportOptions controls;
        controls.controlPoints = true;
        const QString withControls = dir.filePath(QStringLiteral("controls.svg"));
        QVERIFY(write(withControls, exported(p, io::ExportFormat::Svg, controls)));
        int code = -1;
        for (const QString& file : {svgPath, withControls}) {
            const QByteArray lint = run(xmllint, {QStringLiteral("--noout"), QStringLiteral("--dtdvalid"), dtd, file}, &code);
            QVERIFY2(code == 0, lint.constData());
        }
        const QString rsvg = tool(QStringLiteral("rsvg-convert"), "librsvg2-bin");
        const QByteArray rsvgOut = run(rsvg, {QStringLiteral("--dpi-x"), QStringLiteral("200"), QStringLiteral("--dpi-y"),
                                              QStringLiteral("200"), QStringLiteral("-b"), QStringLiteral("white"),
                                              QStringLiteral("-o"), rsvgPng, svgPath}, &code);
        QVERIFY2(code == 0, rsvgOut.constData());
        io::ExportOptions o;
        o.dpi = 200;
        const QImage ours = QImage::fromData(exported(p, io::ExportFormat::Png, o)).convertToFormat(QImage::Format_ARGB32);
        const QImage theirs = QImage(rsvgPng).convertToFormat(QImage::Format_ARGB32);
        QVERIFY(!ours.isNull() && !theirs.isNull());
        QVERIFY2(std::abs(ours.width() - theirs.width()) <= 1 && std::abs(ours.height() - theirs.height()) <= 1,
                 qPrintable(QStringLiteral("%1x%2 vs %3x%4").arg(ours.width()).arg(ours.height()).arg(theirs.width()).arg(theirs.height())));
        const int w = std::min(ours.width(), theirs.width()), h = std::min(ours.height(), theirs.height());
        long inkOurs = 0, mismatched = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const bool a = ink(ours.pixel(x, y)), b = ink(theirs.pixel(x, y));
                inkOurs += a;
                mismatched += a != b;
            }
        QVERIFY(inkOurs > 2000);  // there is a drawing to compare
        qInfo("%ld of %ld ink pixels differ from librsvg", mismatched, inkOurs);
        // anti-aliasing differs along the edges of the strokes: a few percent of the ink
        QVERIFY2(mismatched < inkOurs / 20, qPrintable(QStringLiteral("%1 of %2 ink pixels differ").arg(mismatched).arg(inkOurs)));
    }

    void pdfHasTheRequestedPageAndTheCurveAtTrueScale()
    {
        model::Project p;
        model::CurveData line;  // a 100 mm horizontal line through the page's centre
        line.name = QStringLiteral("Line");
        line.spec.kind = engine::CurveKind::Natural;
        line.spec.points = {Vec3(0, 0, 0), Vec3(100, 0, 0)};
        line.style = {Qt::black, 1.0};
        p.curves.push_back(line);
        io::ExportOptions o;
        o.page = io::ExportOptions::Page::A4;
        const QString pdfPath = dir.filePath(QStringLiteral("a4.pdf"));
        QVERIFY(write(pdfPath, exported(p, io::ExportFormat::Pdf, o)));
        QVERIFY(pageSizeIs(pdfPath, 595.28, 841.89));  // A4 in points (Qt writes whole points)
        // rendered at 25.4 dpi one pixel is one millimetre: the line spans 100 px about the centre
        run(tool(QStringLiteral("pdftoppm"), "poppler-utils"),
            {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("25.4"), QStringLiteral("-singlefile"), pdfPath,
             dir.filePath(QStringLiteral("a4"))});
        const QImage page(dir.filePath(QStringLiteral("a4.png")));
        QVERIFY(!page.isNull());
        QVERIFY(std::abs(page.width() - 210) <= 1 && std::abs(page.height() - 297) <= 1);  // whole points
        int left = page.width(), right = -1;
        for (int x = 0; x < page.width(); ++x)
            for (int y = 140; y <= 156; ++y)
                if (qGray(page.pixel(x, y)) < 160) {
                    left = std::min(left, x);
                    right = std::max(right, x);
                }
        QVERIFY2(std::abs(left - 55) <= 2 && std::abs(right - 155) <= 2, qPrintable(QStringLiteral("ink from %1 to %2").arg(left).arg(right)));
        // landscape, and the drawing's own size
        o.landscape = true;
        QVERIFY(write(pdfPath, exported(p, io::ExportFormat::Pdf, o)));
        QVERIFY(pageSizeIs(pdfPath, 841.89, 595.28));
        o = {};
        QVERIFY(write(pdfPath, exported(p, io::ExportFormat::Pdf, o)));
        QVERIFY(pageSizeIs(pdfPath, 121 / 25.4 * 72, 21 / 25.4 * 72));  // (100 + 1 + 20) x (1 + 20) mm
    }

    // The PDF is written by our own writer: poppler reads it without a complaint, shows its title
    // in any script, and renders it as the program paints its PNG (the same strokes, control
    // points and colours, a translucent curve lighter), at the drawing's own size.
    void pdfRendersLikeTheProgramsOwnPng()
    {
        model::Project p = sampleProject();
        p.title = QStringLiteral("Ω curves 🌀 «test»");
        p.curves[2].style.color.setAlpha(128);
        io::ExportOptions o;
        o.controlPoints = true;
        o.marginMm = 0;
        o.dpi = 200;
        const QString pdfPath = dir.filePath(QStringLiteral("painted.pdf"));
        QVERIFY(write(pdfPath, exported(p, io::ExportFormat::Pdf, o)));
        QProcess info;
        info.start(tool(QStringLiteral("pdfinfo"), "poppler-utils"), {pdfPath});
        QVERIFY(info.waitForFinished(60000));
        QCOMPARE(info.readAllStandardError(), QByteArray());  // no syntax error, no rebuilt xref
        const QString infoText = QString::fromUtf8(info.readAllStandardOutput());
        QVERIFY2(infoText.contains(QRegularExpression(QStringLiteral("Title: +Ω curves 🌀 «test»\n"))), qPrintable(infoText));
        QVERIFY2(infoText.contains(QRegularExpression(QStringLiteral("Creator: +Curve Designer\n"))), qPrintable(infoText));
        run(tool(QStringLiteral("pdftoppm"), "poppler-utils"),
            {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("200"), QStringLiteral("-singlefile"), pdfPath,
             dir.filePath(QStringLiteral("painted"))});
        const QImage theirs = QImage(dir.filePath(QStringLiteral("painted.png"))).convertToFormat(QImage::Format_ARGB32);
        QImage ours = QImage::fromData(exported(p, io::ExportFormat::Png, o)).convertToFormat(QImage::Format_ARGB32);
        QVERIFY(!ours.isNull() && !theirs.isNull());
        QVERIFY2(std::abs(ours.width() - theirs.width()) <= 1 && std::abs(ours.height() - theirs.height()) <= 1,
                 qPrintable(QStringLiteral("%1x%2 vs %3x%4").arg(ours.width()).arg(ours.height()).arg(theirs.width()).arg(theirs.height())));
        // the curves, coloured, pixel by pixel; the grey control layer (thin lines that poppler
        // draws a pixel wide at the least, darker than Qt's anti-aliasing) by its presence
        auto coloured = [](QRgb c) { return ink(c) && std::max({qRed(c), qGreen(c), qBlue(c)}) - std::min({qRed(c), qGreen(c), qBlue(c)}) > 40; };
        auto grey = [](QRgb c) { return qGray(c) < 235 && std::max({qRed(c), qGreen(c), qBlue(c)}) - std::min({qRed(c), qGreen(c), qBlue(c)}) < 12; };
        const int w = std::min(ours.width(), theirs.width()), h = std::min(ours.height(), theirs.height());
        long inkOurs = 0, mismatched = 0, both = 0, greyOurs = 0, greyTheirs = 0;
        double colourDifference = 0;
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x) {
                const QRgb a = ours.pixel(x, y), b = theirs.pixel(x, y);
                inkOurs += coloured(a);
                mismatched += coloured(a) != coloured(b);
                greyOurs += grey(a);
                greyTheirs += grey(b);
                if (coloured(a) && coloured(b)) {
                    ++both;
                    colourDifference += std::abs(qRed(a) - qRed(b)) + std::abs(qGreen(a) - qGreen(b)) + std::abs(qBlue(a) - qBlue(b));
                }
            }
        QVERIFY(inkOurs > 2000);
        qInfo("%ld of %ld coloured pixels differ from poppler's rendering, mean colour difference %.1f; grey %ld and %ld", mismatched,
              inkOurs, colourDifference / std::max(both, 1L), greyOurs, greyTheirs);
        QVERIFY2(mismatched < inkOurs / 20, qPrintable(QStringLiteral("%1 of %2 ink pixels differ").arg(mismatched).arg(inkOurs)));
        QVERIFY2(colourDifference / std::max(both, 1L) < 45, "the colours differ");  // anti-aliasing, sums of three channels
        QVERIFY(greyOurs > 1000 && greyTheirs > greyOurs / 2 && greyTheirs < greyOurs * 2);
        // margins that leave no room on the page are refused by name
        o.page = io::ExportOptions::Page::A3;
        o.marginMm = 150;  // more than half of 297 mm
        const auto refused = io::exportBytes(io::collectDrawing(p, o), io::ExportFormat::Pdf, o, QStringLiteral("m.pdf"));
        QVERIFY(std::holds_alternative<io::Error>(refused));
        QCOMPARE(std::get<io::Error>(refused).text(), QStringLiteral("m.pdf: the page does not fit its margins"));
    }

    // A long curve's page content is cut into several deflated streams; poppler reads their
    // concatenation as one path, without a word, and draws the whole circle.
    void aLongCurveSpansSeveralContentStreams()
    {
        model::Project p;
        model::CurveData circle;
        circle.name = QStringLiteral("Circle");
        circle.spec.kind = engine::CurveKind::CatmullRom;
        circle.spec.closed = true;
        for (int i = 0; i < 60000; ++i) {
            const double a = 2 * M_PI * i / 60000;
            circle.spec.points.emplace_back(50 + 40 * std::cos(a), 50 + 40 * std::sin(a), 0);
        }
        circle.style = {Qt::black, 1.0};
        p.curves.push_back(circle);
        const QByteArray pdf = exported(p, io::ExportFormat::Pdf);
        QVERIFY2(pdf.count("/FlateDecode") > 2, qPrintable(QString::number(pdf.count("/FlateDecode"))));
        const QString path = dir.filePath(QStringLiteral("circle.pdf"));
        QVERIFY(write(path, pdf));
        QProcess render;
        render.start(tool(QStringLiteral("pdftoppm"), "poppler-utils"),
                     {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("25.4"), QStringLiteral("-singlefile"), path,
                      dir.filePath(QStringLiteral("circle"))});
        QVERIFY(render.waitForFinished(60000));
        QCOMPARE(render.readAllStandardError(), QByteArray());
        const QImage page(dir.filePath(QStringLiteral("circle.png")));
        QVERIFY(!page.isNull());
        // one pixel a millimetre; the page has 10 mm margins and the drawing 0.5 mm of stroke
        const double centre = 10 + 40.5;
        int inked = 0;
        for (int k = 0; k < 360; ++k) {
            const double a = 2 * M_PI * k / 360;
            bool near = false;
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx)
                    near = near || qGray(page.pixel(int(centre + 40 * std::cos(a)) + dx, int(centre - 40 * std::sin(a)) + dy)) < 200;
            inked += near;
        }
        QCOMPARE(inked, 360);
    }

    // Every way of writing curves to DXF, read back by ezdxf: one SPLINE per curve (knots of
    // multiplicity 3), one per piece (the default), a polyline within the tolerance; each entity
    // with the curve's true colour and nearest lineweight; a px drawing written in millimetres.
    void dxfReadsBackWithEzdxf_data()
    {
        QTest::addColumn<int>("mode");
        QTest::addColumn<model::Units>("units");
        QTest::newRow("spline per curve") << int(io::ExportOptions::DxfCurves::SplinePerCurve) << model::Units::Millimetres;
        QTest::newRow("spline per piece") << int(io::ExportOptions::DxfCurves::SplinePerPiece) << model::Units::Millimetres;
        QTest::newRow("polyline") << int(io::ExportOptions::DxfCurves::Polyline) << model::Units::Millimetres;
        QTest::newRow("px as mm") << int(io::ExportOptions::DxfCurves::SplinePerPiece) << model::Units::Pixels;
        QTest::newRow("polyline in inches") << int(io::ExportOptions::DxfCurves::Polyline) << model::Units::Inches;
    }
    void dxfReadsBackWithEzdxf()
    {
        QFETCH(int, mode);
        QFETCH(model::Units, units);
        model::Project p = sampleProject();
        p.units = units;
        model::CurveData space;  // and a 3-D curve
        space.name = QStringLiteral("Helix");
        space.spec.kind = engine::CurveKind::CatmullRom;
        space.spec.dimension = 3;
        space.style.width = 0.5;
        for (int i = 0; i < 6; ++i)
            space.spec.points.push_back(Vec3(10 * std::cos(i), 10 * std::sin(i), 2.5 * i));
        p.curves.push_back(space);
        io::ExportOptions options;
        options.dxfCurves = io::ExportOptions::DxfCurves(mode);
        options.dxfToleranceMm = 0.02;
        const QString dxfPath = dir.filePath(QStringLiteral("drawing.dxf")), expectedPath = dir.filePath(QStringLiteral("expected.json"));
        QVERIFY(write(dxfPath, exported(p, io::ExportFormat::Dxf, options)));
        const double scale = units == model::Units::Pixels ? 25.4 / 96 : 1.0;  // px are written as mm
        QJsonArray splines, polylines;
        for (std::size_t i = 0; i < p.curves.size(); ++i) {
            const auto pieces = engineBezier(p.curves[i]);
            const QString layer = QStringLiteral("C%1-%2").arg(i + 1).arg(p.curves[i].name);
            const int lineweight = io::nearestLineweight(p.curves[i].style.width * model::millimetresPerUnit(units));
            const qint64 color = p.curves[i].style.color.rgb() & 0xffffff;
            auto add = [&](QJsonArray& points, const Vec3& v) { points.append(QJsonArray{v.x() * scale, v.y() * scale, v.z() * scale}); };
            auto entry = [&](const QJsonArray& points) {
                return QJsonObject{{QStringLiteral("layer"), layer}, {QStringLiteral("control_points"), points},
                                   {QStringLiteral("true_color"), color}, {QStringLiteral("lineweight"), lineweight}};
            };
            if (options.dxfCurves == io::ExportOptions::DxfCurves::SplinePerCurve) {
                QJsonArray points;
                add(points, pieces.front().p0);
                for (const auto& z : pieces) {
                    add(points, z.c1);
                    add(points, z.c2);
                    add(points, z.p3);
                }
                splines.append(entry(points));
            } else if (options.dxfCurves == io::ExportOptions::DxfCurves::SplinePerPiece) {
                for (const auto& z : pieces) {
                    QJsonArray points;
                    for (const Vec3& v : {z.p0, z.c1, z.c2, z.p3})
                        add(points, v);
                    splines.append(entry(points));
                }
            } else {
                QJsonArray all;
                for (const auto& z : pieces) {
                    QJsonArray piece;
                    for (const Vec3& v : {z.p0, z.c1, z.c2, z.p3})
                        add(piece, v);
                    all.append(piece);
                }
                QJsonObject polyline = entry({});
                polyline.remove(QStringLiteral("control_points"));
                polyline.insert(QStringLiteral("pieces"), all);
                polyline.insert(QStringLiteral("closed"), p.curves[i].spec.closed);
                polylines.append(polyline);
            }
        }
        const double tolerance = options.dxfToleranceMm / (units == model::Units::Inches ? 25.4 : 1.0);
        QVERIFY(write(expectedPath, QJsonDocument(QJsonObject{{QStringLiteral("insunits"), units == model::Units::Inches ? 1 : 4},
                                                              {QStringLiteral("splines"), splines},
                                                              {QStringLiteral("polylines"), polylines},
                                                              {QStringLiteral("tolerance"), tolerance}})
                                        .toJson()));
        int code = -1;
        const QByteArray result = run(QStringLiteral("/usr/bin/python3"), {QStringLiteral(CURVES_SOURCE_DIR "/tests/io/check_dxf.py"), dxfPath, expectedPath}, &code);
        QVERIFY2(code == 0 && result.trimmed() == "ok", result.constData());
    }

    void pngHasItsSizeDpiAndTheDrawing()
    {
        const model::Project p = sampleProject();
        io::ExportOptions o;
        o.dpi = 150;
        const QByteArray png = exported(p, io::ExportFormat::Png, o);
        const io::Drawing d = io::collectDrawing(p, o);
        QImage image = QImage::fromData(png, "PNG");
        QCOMPARE(image.width(), int(std::ceil(d.width() / 25.4 * 150)));
        QCOMPARE(image.height(), int(std::ceil(d.height() / 25.4 * 150)));
        QCOMPARE(std::lround(image.dotsPerMeterX() * 0.0254), 150L);
        const Vec3 onCurve = std::get<engine::PiecewiseCurve>(engine::PiecewiseCurve::build(p.curves[0].spec)).point(1, 0.5);
        const double s = 150 / 25.4;
        const QPoint at(int((onCurve.x() - d.minX) * s), int((d.maxY - onCurve.y()) * s));
        bool found = false;
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx)
                found = found || ink(image.pixel(at + QPoint(dx, dy)));
        QVERIFY(found);
        QCOMPARE(image.pixel(0, image.height() - 1), qRgb(255, 255, 255));
        o.transparent = true;
        o.pixelWidth = 400;
        image = QImage::fromData(exported(p, io::ExportFormat::Png, o), "PNG");
        QCOMPARE(image.width(), 400);
        QVERIFY(image.hasAlphaChannel());
        QCOMPARE(qAlpha(image.pixel(0, image.height() - 1)), 0);
        o.pixelWidth = 0;
        o.dpi = 10000;  // far too many pixels: refused with a message, not a crash
        auto refused = io::exportBytes(io::collectDrawing(p, o), io::ExportFormat::Png, o, QStringLiteral("big.png"));
        QVERIFY(std::holds_alternative<io::Error>(refused));
    }

    void exportsAreAtomicAndRefuseUnknownFormats()
    {
        const model::Project p = sampleProject();
        QVERIFY(io::exportDrawing(p, dir.filePath(QStringLiteral("x.svgz")), {}));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("x.svgz"))));
        const QString missingDir = dir.filePath(QStringLiteral("none/x.pdf"));
        const auto e = io::exportDrawing(p, missingDir, {});
        QVERIFY(e);
        QVERIFY(e->text().startsWith(missingDir + QStringLiteral(": cannot be written")));
        for (const char* suffix : {"svg", "pdf", "png", "dxf"}) {
            const QString path = dir.filePath(QStringLiteral("ok.") + QLatin1String(suffix));
            QVERIFY(!io::exportDrawing(p, path, {}));
            QVERIFY(QFile(path).size() > 100);
        }
    }

    void aHighDegreePolynomialIsNamedAsApproximated()
    {
        model::Project p;
        model::CurveData c;
        c.name = QStringLiteral("Wiggle");
        c.spec.kind = engine::CurveKind::Polynomial;
        for (int i = 0; i < 9; ++i)
            c.spec.points.push_back(Vec3(i, (i % 2) * 3.0, 0));
        p.curves.push_back(c);
        const io::Drawing d = io::collectDrawing(p, {});
        QCOMPARE(d.notes.size(), 1);
        QVERIFY(d.notes.front().startsWith(QStringLiteral("Wiggle is a polynomial of degree above 3, exported as cubic pieces within")));
        QVERIFY(!d.curves.front().exact);
    }
};

QTEST_MAIN(Export)
#include "tst_export.moc"
