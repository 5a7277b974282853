// The command line, run as the real binary: --sample on every kind, open and closed, 2-D and 3-D,
// prints exactly the engine's points; --export writes SVG; every bad project file and every bad
// argument exits with code 2, one message on stderr naming the file and the field, nothing on
// stdout, and no output file; no display is needed.

#include "engine/piecewise_curve.h"
#include "io/project_file.h"
#include "io/project_writer.h"
#include "support/bad_files.h"

#include <QImage>
#include <QDir>
#include <QProcess>
#include <QRegularExpression>
#include <QTemporaryDir>
#include <QTest>
#include <QXmlStreamReader>

using namespace curves;
using engine::CurveKind;
using engine::Vec3;

namespace {

struct Run {
    int exitCode = -1;
    QByteArray out, err;
};

Run run(const QStringList& arguments, const QProcessEnvironment& env = QProcessEnvironment::systemEnvironment())
{
    QProcess p;
    p.setProcessEnvironment(env);
    p.start(QStringLiteral(CURVEDESIGNER_EXE), arguments);
    if (!p.waitForFinished(60000))
        return {};
    return {p.exitStatus() == QProcess::NormalExit ? p.exitCode() : -1, p.readAllStandardOutput(), p.readAllStandardError()};
}

model::Project everyKind()
{
    model::Project p;
    auto add = [&](CurveKind kind, bool closed, int dimension, int n) {
        model::CurveData c;
        c.name = QString::fromLatin1(engine::kindName(kind).data());
        c.spec.kind = kind;
        c.spec.closed = closed;
        c.spec.dimension = dimension;
        for (int i = 0; i < n; ++i)
            c.spec.points.push_back(Vec3(i * 1.5 + 0.1 * (i % 3), std::sin(i * 0.9) * 4, dimension == 3 ? std::cos(i * 0.7) : 0));
        if (kind == CurveKind::Hermite)
            c.spec.tangents.assign(std::size_t(n), Vec3(1, 0.5, dimension == 3 ? 0.25 : 0));
        c.spec.tension = kind == CurveKind::Cardinal ? 0.3 : 0;
        c.spec.parameterization = kind == CurveKind::CatmullRom ? engine::Parameterization::Centripetal : engine::Parameterization::Chordal;
        p.curves.push_back(c);
    };
    for (CurveKind kind : engine::allCurveKinds)
        for (bool closed : {false, true}) {
            if (closed && engine::isGraphKind(kind))
                continue;
            const int n = kind == CurveKind::Bezier ? (closed ? 9 : 10) : 7;
            add(kind, closed, 2, n);
            if (!engine::isPlanarKind(kind))
                add(kind, closed, 3, n);
        }
    return p;
}

}  // namespace

class Cli final : public QObject {
    Q_OBJECT

private:
    QTemporaryDir dir;

private slots:
    void helpAndVersionWork()
    {
        const Run help = run({QStringLiteral("--help")});
        QCOMPARE(help.exitCode, 0);
        QVERIFY(help.out.contains("--sample <N>"));
        QVERIFY(help.out.contains("--export <OUT>"));
        const Run version = run({QStringLiteral("--version")});
        QCOMPARE(version.exitCode, 0);
        QCOMPARE(version.out, QByteArray("curvedesigner " CURVES_VERSION "\n"));
    }

    void sampleOnEveryKindPrintsTheEnginesPoints()
    {
        const model::Project project = everyKind();
        const QString path = dir.filePath(QStringLiteral("kinds.curves"));
        QVERIFY(!io::saveProject(path, project));
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM"));  // headless without help
        const Run r = run({QStringLiteral("--sample"), QStringLiteral("5"), path}, env);
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.err, QByteArray());
        const QList<QByteArray> lines = r.out.split('\n');
        QCOMPARE(lines.front(), QByteArray("curve,segment,t,x,y,z"));
        int row = 1;
        for (std::size_t c = 0; c < project.curves.size(); ++c) {
            const auto curve = std::get<engine::PiecewiseCurve>(engine::PiecewiseCurve::build(project.curves[c].spec));
            for (int s = 0; s < curve.segmentCount(); ++s)
                for (int j = 0; j < 5; ++j) {
                    const double t = j / 4.0;
                    const Vec3 p = curve.point(s, t);
                    const QByteArray expected = QByteArray::number(qulonglong(c)) + ',' + QByteArray::number(s) + ',' +
                                                io::formatNumber(t) + ',' + io::formatNumber(p.x()) + ',' +
                                                io::formatNumber(p.y()) + ',' + io::formatNumber(p.z());
                    QCOMPARE(lines[row++], expected);
                }
        }
        QCOMPARE(lines[row], QByteArray());  // the final newline, and nothing after it
        QCOMPARE(row + 1, int(lines.size()));
    }

    void sampleOfAPlaneProjectHasNoZColumn()
    {
        const Run r = run({QStringLiteral("--sample"), QStringLiteral("2"),
                           QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/chapter-cubic.curves")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out, QByteArray("curve,segment,t,x,y\n0,0,0,-1,2\n0,0,1,0,0\n0,1,0,0,0\n0,1,1,1,-2\n0,2,0,1,-2\n0,2,1,2,0\n"));
    }

    void progressIsShownOnlyOnATerminal()
    {
        const QString example = QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/bspline-outline.curves");
        const Run piped = run({QStringLiteral("--sample"), QStringLiteral("3"), example});
        QCOMPARE(piped.exitCode, 0);
        QCOMPARE(piped.err, QByteArray());  // not a terminal: only messages that matter
        // script(1) gives the program a terminal for stderr; the samples go to a file
        const QString csv = dir.filePath(QStringLiteral("progress.csv")), svg = dir.filePath(QStringLiteral("progress.svg"));
        for (const QString& command : {QStringLiteral("%1 --sample 3 %2 > %3").arg(QStringLiteral(CURVEDESIGNER_EXE), example, csv),
                                       QStringLiteral("%1 --export %3 %2").arg(QStringLiteral(CURVEDESIGNER_EXE), example, svg)}) {
            QProcess p;
            p.start(QStringLiteral("script"), {QStringLiteral("-qec"), command, QStringLiteral("/dev/null")});
            QVERIFY(p.waitForFinished(60000));
            QCOMPARE(p.exitCode(), 0);
            const QString shown = QString::fromUtf8(p.readAllStandardOutput());
            QVERIFY2(shown.contains(QRegularExpression(QStringLiteral("curvedesigner: reading bspline-outline.curves \\(.+\\)\\.\\.\\. [0-9]+\\.[0-9] s"))),
                     qPrintable(shown));
            QVERIFY2(shown.contains(QStringLiteral("solving and sampling... ")) || shown.contains(QStringLiteral("exporting progress.svg... ")), qPrintable(shown));
        }
        QFile samples(csv);
        QVERIFY(samples.open(QIODevice::ReadOnly));
        QCOMPARE(samples.readAll(), piped.out);  // the samples are untouched by the progress lines
    }

    void aFullDiskIsAnErrorNotAShortFile()
    {
        for (const char* samples : {"2", "5000"}) {  // a short CSV, and one of several megabytes
            QProcess p;
            p.setStandardOutputFile(QStringLiteral("/dev/full"));
            p.start(QStringLiteral(CURVEDESIGNER_EXE), {QStringLiteral("--sample"), QString::fromLatin1(samples),
                                                       QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/bspline-outline.curves")});
            QVERIFY(p.waitForFinished(60000));
            QCOMPARE(p.exitCode(), 2);
            const QString err = QString::fromUtf8(p.readAllStandardError());
            QVERIFY2(err.startsWith(QStringLiteral("curvedesigner: standard output: the samples could not all be written (")), qPrintable(err));
        }
    }

    void aFileSizeLimitIsAnErrorNotACrash()
    {
        // ulimit -f 1: writes past 1 KiB fail (SIGXFSZ would kill a process that does not ignore it)
        QTemporaryDir scratch;
        const QString target = scratch.filePath(QStringLiteral("big.svg"));
        QProcess p;
        p.start(QStringLiteral("bash"), {QStringLiteral("-c"), QStringLiteral("ulimit -f 1; exec \"$0\" \"$@\""), QStringLiteral(CURVEDESIGNER_EXE),
                                        QStringLiteral("--export"), target,
                                        QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/cardinal-tension.curves")});
        QVERIFY(p.waitForFinished(60000));
        QCOMPARE(p.exitStatus(), QProcess::NormalExit);
        QCOMPARE(p.exitCode(), 2);
        const QString err = QString::fromUtf8(p.readAllStandardError());
        QVERIFY2(err.contains(QStringLiteral("big.svg")), qPrintable(err));
        QVERIFY(!QFile::exists(target));  // no torn file left behind
    }

    void aSaveWhoseDataDidNotReachTheDiskIsReported()
    {
        QTemporaryDir scratch;
        const QString target = scratch.filePath(QStringLiteral("drawing.svg"));
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.insert(QStringLiteral("LD_PRELOAD"), QStringLiteral(FAIL_FDATASYNC_LIBRARY));
        env.insert(QStringLiteral("ASAN_OPTIONS"), QStringLiteral("verify_asan_link_order=0"));  // the sanitizer build
        const Run r = run({QStringLiteral("--export"), target, QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/chapter-cubic.curves")}, env);
        QCOMPARE(r.exitCode, 2);
        QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("did not reach the disk")), r.err.constData());
        QVERIFY(!QFile::exists(target));  // nothing claims to be saved
        QCOMPARE(QDir(scratch.path()).entryList(QDir::Files | QDir::Hidden).size(), 0);  // and no temporary file is left
    }

    void anExportNeverOverwritesItsProject()
    {
        QTemporaryDir scratch;
        const QString project = scratch.filePath(QStringLiteral("drawing.svg"));  // a project named .svg
        QVERIFY(QFile::copy(QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/chapter-cubic.curves"), project));
        QFile original(project);
        QVERIFY(original.open(QIODevice::ReadOnly));
        const QByteArray before = original.readAll();
        original.close();
        const QString link = scratch.filePath(QStringLiteral("link.svg"));
        QVERIFY(QFile::link(project, link));
        for (const QString& target : {project, link, scratch.filePath(QStringLiteral("./drawing.svg"))}) {
            const Run r = run({QStringLiteral("--export"), target, project});
            QCOMPARE(r.exitCode, 2);
            QVERIFY2(QString::fromUtf8(r.err).contains(QStringLiteral("is the project being exported")), r.err.constData());
            QVERIFY(original.open(QIODevice::ReadOnly));
            QCOMPARE(original.readAll(), before);
            original.close();
        }
    }

    // --import: a points file becomes a project, curves parted by blank lines; --sample's CSV
    // imports back to the very points it wrote; a bad line exits 2 naming it, writing nothing.
    void importMakesAProjectOfPoints()
    {
        const auto write = [this](const char* name, const QByteArray& text) {
            QFile f(dir.filePath(QLatin1String(name)));
            if (f.open(QIODevice::WriteOnly))
                f.write(text);
            return f.fileName();
        };
        const QString csv = write("points.csv", "x;y\n0;0\n10,5;4\n20;-1\n\n0;10\n5;12\n9;10\n");
        const QString out = dir.filePath(QStringLiteral("points.curves"));
        Run r = run({QStringLiteral("--import"), csv, QStringLiteral("--kind"), QStringLiteral("natural"), QStringLiteral("--output"), out});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        auto loaded = io::loadProject(out);
        QVERIFY(std::holds_alternative<io::LoadedProject>(loaded));
        const model::Project& p = std::get<io::LoadedProject>(loaded).project;
        QCOMPARE(p.curves.size(), std::size_t(2));
        QCOMPARE(p.curves[0].spec.kind, CurveKind::Natural);
        QCOMPARE(p.curves[0].spec.points, (std::vector{Vec3(0, 0, 0), Vec3(10.5, 4, 0), Vec3(20, -1, 0)}));
        QCOMPARE(p.curves[1].name, QStringLiteral("Points 2"));
        // --sample's CSV back
        r = run({QStringLiteral("--sample"), QStringLiteral("4"), QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/helix.curves")});
        QCOMPARE(r.exitCode, 0);
        const QString samples = write("helix.csv", r.out);
        const QString back = dir.filePath(QStringLiteral("helix-points.curves"));
        QCOMPARE(run({QStringLiteral("--import"), samples, QStringLiteral("--output"), back}).exitCode, 0);
        auto helix = io::loadProject(back);
        QVERIFY(std::holds_alternative<io::LoadedProject>(helix));
        const auto& points = std::get<io::LoadedProject>(helix).project.curves.front().spec.points;
        QCOMPARE(points.front(), (Vec3(20, 0, 0)));  // the helix starts at (20, 0, 0)
        QCOMPARE(std::get<io::LoadedProject>(helix).project.curves.front().spec.dimension, 3);
        // a bad line: named, nothing written
        const QString bad = write("bad.csv", "0,0\n1,one\n2,2\n");
        const QString none = dir.filePath(QStringLiteral("none.curves"));
        r = run({QStringLiteral("--import"), bad, QStringLiteral("--output"), none});
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(QString::fromUtf8(r.err).trimmed(), QStringLiteral("curvedesigner: %1: line 2: column 2 is not a number: \"one\"").arg(bad));
        QVERIFY(!QFile::exists(none));
    }

    // --import of an SVG file: its curves in its own units, what it skips said on stderr; an
    // element it has wrong exits 2 naming the line and element, writing nothing.
    void importMakesAProjectOfAnSvg()
    {
        const auto write = [this](const char* name, const QByteArray& text) {
            QFile f(dir.filePath(QLatin1String(name)));
            if (f.open(QIODevice::WriteOnly))
                f.write(text);
            return f.fileName();
        };
        const QString svg = write("drawing.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"4in\" height=\"2in\" viewBox=\"0 0 400 200\">\n"
                                                 "<title>Two shapes</title>\n<circle id=\"wheel\" cx=\"100\" cy=\"100\" r=\"50\" stroke=\"red\"/>\n"
                                                 "<path id=\"base\" d=\"M 0 190 H 400\" stroke=\"#00f\" stroke-width=\"2\"/>\n<text>label</text>\n</svg>\n");
        const QString out = dir.filePath(QStringLiteral("drawing.curves"));
        Run r = run({QStringLiteral("--import"), svg, QStringLiteral("--output"), out});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(r.err.contains("line 5, <text>: text is not imported"));
        auto loaded = io::loadProject(out);
        QVERIFY(std::holds_alternative<io::LoadedProject>(loaded));
        const model::Project& p = std::get<io::LoadedProject>(loaded).project;
        QCOMPARE(p.title, QStringLiteral("Two shapes"));
        QCOMPARE(p.units, model::Units::Inches);
        QCOMPARE(p.curves.size(), std::size_t(2));
        QCOMPARE(p.curves[0].name, QStringLiteral("wheel"));
        QCOMPARE(p.curves[0].spec.kind, CurveKind::Bezier);
        QCOMPARE(p.curves[0].spec.points.front(), Vec3(1.5, -1, 0));  // 100 units to the inch
        QVERIFY((p.curves[1].spec.points.back() - Vec3(4, -1.9, 0)).norm() < 1e-15);
        QVERIFY(std::abs(p.curves[1].style.width - 0.02) < 1e-15);
        // a broken element: named, nothing written
        const QString bad = write("bad.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\">\n<path id=\"p\" d=\"M 0 0 Q 1\"/>\n</svg>\n");
        const QString none = dir.filePath(QStringLiteral("none.curves"));
        r = run({QStringLiteral("--import"), bad, QStringLiteral("--output"), none});
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(QString::fromUtf8(r.err).trimmed(),
                 QStringLiteral("curvedesigner: %1: line 2, <path id=\"p\">: d at offset 9: expected a number, got the end; the element is left out")
                     .arg(bad));
        QVERIFY(!QFile::exists(none));
        r = run({QStringLiteral("--import"), svg, QStringLiteral("--kind"), QStringLiteral("natural"), QStringLiteral("--output"), none});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--kind: the curves of an SVG or DXF file keep their own kinds"));
        QVERIFY(!QFile::exists(none));
    }

    // --import --fit: a dense points file becomes few control points within the tolerance.
    void importFitsDensePoints()
    {
        QFile f(dir.filePath(QStringLiteral("scan.csv")));
        QVERIFY(f.open(QIODevice::WriteOnly));
        for (int i = 0; i <= 5000; ++i)
            f.write(QByteArray::number(i * 0.02, 'g', 17) + ',' + QByteArray::number(10 * std::sin(i * 0.02 * 0.1), 'g', 17) + '\n');
        f.close();
        for (const char* kind : {"bezier", "bspline"}) {
            const QString out = dir.filePath(QStringLiteral("scan-%1.curves").arg(QLatin1String(kind)));
            const Run r = run({QStringLiteral("--import"), f.fileName(), QStringLiteral("--fit"), QStringLiteral("0.01"), QStringLiteral("--kind"),
                               QLatin1String(kind), QStringLiteral("--output"), out});
            QVERIFY2(r.exitCode == 0, r.err.constData());
            const model::Project p = std::get<io::LoadedProject>(io::loadProject(out)).project;
            QCOMPARE(p.curves.size(), std::size_t(1));
            QCOMPARE(p.curves[0].spec.kind, QLatin1String(kind) == QLatin1String("bezier") ? CurveKind::Bezier : CurveKind::BSpline);
            QVERIFY2(p.curves[0].spec.points.size() < 100, qPrintable(QString::number(p.curves[0].spec.points.size())));
        }
        Run r = run({QStringLiteral("--import"), f.fileName(), QStringLiteral("--fit"), QStringLiteral("-1"), QStringLiteral("--output"), dir.filePath(QStringLiteral("x.curves"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--fit: expected a tolerance above 0"));
        r = run({QStringLiteral("--import"), f.fileName(), QStringLiteral("--fit"), QStringLiteral("0.1"), QStringLiteral("--kind"), QStringLiteral("natural"),
                 QStringLiteral("--output"), dir.filePath(QStringLiteral("x.curves"))});
        QCOMPARE(r.exitCode, 2);
        QVERIFY(r.err.contains("--fit makes bezier or b-spline curves"));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("x.curves"))));
    }

    // --import of a DXF file: its entities in its $INSUNITS; our own DXF export imports back.
    void importMakesAProjectOfADxf()
    {
        const QString out = dir.filePath(QStringLiteral("shapes.curves"));
        Run r = run({QStringLiteral("--import"), QStringLiteral(CURVES_TEST_DATA "/dxf/inches-r2000.dxf"), QStringLiteral("--output"), out});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        QVERIFY(r.err.contains("polyline bulges drawn as cubic pieces"));
        auto loaded = io::loadProject(out);
        QVERIFY(std::holds_alternative<io::LoadedProject>(loaded));
        const model::Project& p = std::get<io::LoadedProject>(loaded).project;
        QCOMPARE(p.units, model::Units::Inches);
        QCOMPARE(p.curves.size(), std::size_t(2));
        QCOMPARE(p.curves[0].spec.points.back(), Vec3(2, 1, 0));
        QVERIFY(p.curves[1].spec.closed);
        // export, import back
        const QString dxf = dir.filePath(QStringLiteral("leaf.dxf"));
        QCOMPARE(run({QStringLiteral("--export"), dxf, QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/bezier-outline.curves")}).exitCode, 0);
        const QString back = dir.filePath(QStringLiteral("leaf.curves"));
        r = run({QStringLiteral("--import"), dxf, QStringLiteral("--output"), back});
        QVERIFY2(r.exitCode == 0, r.err.constData());
        auto original = io::loadProject(QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/bezier-outline.curves"));
        auto imported = io::loadProject(back);
        QVERIFY(std::holds_alternative<io::LoadedProject>(imported));
        const auto& a = std::get<io::LoadedProject>(original).project.curves;
        const auto& b = std::get<io::LoadedProject>(imported).project.curves;
        QCOMPARE(b.size(), a.size());
        QCOMPARE(b.front().name, a.front().name);
        QCOMPARE(b.front().spec.points, a.front().spec.points);  // a Bézier curve exported and imported: the very points
    }

    void exportWritesAnSvgOfTheVisibleCurves()
    {
        const QString out = dir.filePath(QStringLiteral("leaf.svg"));
        const Run r = run({QStringLiteral("--export"), out, QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/bezier-outline.curves")});
        QCOMPARE(r.exitCode, 0);
        QCOMPARE(r.out, QByteArray());
        QFile f(out);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QXmlStreamReader xml(&f);
        int paths = 0;
        while (!xml.atEnd())
            if (xml.readNext() == QXmlStreamReader::StartElement && xml.name() == QLatin1String("path")) {
                ++paths;
                QVERIFY(xml.attributes().value(QLatin1String("d")).startsWith(QLatin1String("M ")));
            }
        QVERIFY2(!xml.hasError(), qPrintable(xml.errorString()));
        QCOMPARE(paths, 2);
    }

    void exportWritesEveryFormatWithoutADisplay()
    {
        QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
        env.remove(QStringLiteral("DISPLAY"));
        env.remove(QStringLiteral("QT_QPA_PLATFORM"));
        const QString example = QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/cardinal-tension.curves");
        const std::pair<const char*, QByteArray> formats[] = {
            {"svg", "<?xml"}, {"pdf", "%PDF"}, {"png", "\x89PNG"}, {"dxf", "999\ndxflib"}};
        for (const auto& [suffix, magic] : formats) {
            const QString out = dir.filePath(QStringLiteral("all.") + QLatin1String(suffix));
            const Run r = run({QStringLiteral("--export"), out, example}, env);
            QVERIFY2(r.exitCode == 0, r.err.constData());
            QCOMPARE(r.out, QByteArray());
            QFile f(out);
            QVERIFY(f.open(QIODevice::ReadOnly));
            QVERIFY2(f.readAll().startsWith(magic), suffix);
        }
    }

    // --view front draws x and z: the helix's drawing spans its rise, z from 0 to 40 mm (plus half
    // the stroke), where the top view spans y from -20 to 20; the SVG says which view it is, and
    // the names are accepted in any case.
    void exportViewIsChosenOnTheCommandLine()
    {
        const QString helix = QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/helix.curves");
        const QString svg = dir.filePath(QStringLiteral("helix.svg"));
        auto exportedSvg = [&](const QStringList& view) {
            QStringList args{QStringLiteral("--export"), svg};
            args << view << helix;
            const Run r = run(args);
            if (r.exitCode != 0)
                qWarning("%s", r.err.constData());
            QFile f(svg);
            return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
        };
        auto verticalSpan = [](const QByteArray& svgText) {  // from the viewBox, y up
            const auto m = QRegularExpression(QStringLiteral("viewBox=\"[-0-9.e]+ ([-0-9.e]+) [-0-9.e]+ ([-0-9.e]+)\""))
                               .match(QString::fromUtf8(svgText));
            const double top = m.hasMatch() ? -m.captured(1).toDouble() : 0.0;
            return std::pair(top - (m.hasMatch() ? m.captured(2).toDouble() : 0.0), top);
        };
        const QByteArray front = exportedSvg({QStringLiteral("--view"), QStringLiteral("front")});
        QVERIFY(front.contains("<desc>Front (x–z) view</desc>"));
        const auto project = std::get<io::LoadedProject>(io::loadProject(helix)).project;
        const double width = project.curves.front().style.width;
        const auto [frontLow, frontHigh] = verticalSpan(front);
        QVERIFY2(std::abs(frontLow + width / 2) < 1e-9 && std::abs(frontHigh - 40.0 - width / 2) < 1e-9, front.left(400).constData());
        const auto [topLow, topHigh] = verticalSpan(exportedSvg({}));
        QVERIFY(std::abs(topLow + 20.0 + width / 2) < 1e-3 && std::abs(topHigh - 20.0 - width / 2) < 1e-3);
        QVERIFY(exportedSvg({QStringLiteral("--view"), QStringLiteral("ISO")}).contains("<desc>Isometric view</desc>"));
        QVERIFY(exportedSvg({QStringLiteral("--view"), QStringLiteral("right")}).contains("<desc>Right (y–z) view</desc>"));
    }

    void exportOptionsReachTheFile()
    {
        const QString example = QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/bezier-outline.curves");
        const QString png = dir.filePath(QStringLiteral("opt.png"));
        QCOMPARE(run({QStringLiteral("--export"), png, QStringLiteral("--dpi"), QStringLiteral("50.8"), example}).exitCode, 0);
        QImage image(png);
        QCOMPARE(std::lround(image.dotsPerMeterX() * 0.0254), 51L);
        QCOMPARE(run({QStringLiteral("--export"), png, QStringLiteral("--width"), QStringLiteral("321"), example}).exitCode, 0);
        QCOMPARE(QImage(png).width(), 321);
        // DXF: SPLINEs per piece by default, one per curve, or polylines
        const QString dxf = dir.filePath(QStringLiteral("opt.dxf"));
        const auto entities = [&](const char* type) {
            QFile d(dxf);
            return d.open(QIODevice::ReadOnly) ? d.readAll().count(QByteArray("\n") + type + "\n") : -1;
        };
        const auto leaf = std::get<io::LoadedProject>(io::loadProject(example)).project;
        const qsizetype pieces = qsizetype((leaf.curves[0].spec.points.size() + leaf.curves[1].spec.points.size()) / 3);
        QCOMPARE(run({QStringLiteral("--export"), dxf, example}).exitCode, 0);
        QCOMPARE(entities("SPLINE"), pieces);  // both curves closed: one piece per three points
        QCOMPARE(run({QStringLiteral("--export"), dxf, QStringLiteral("--dxf-curves"), QStringLiteral("curve"), example}).exitCode, 0);
        QCOMPARE(entities("SPLINE"), qsizetype(2));
        QCOMPARE(run({QStringLiteral("--export"), dxf, QStringLiteral("--dxf-curves"), QStringLiteral("polyline"), QStringLiteral("--dxf-tolerance"),
                      QStringLiteral("0.05"), example}).exitCode, 0);
        QCOMPARE(entities("LWPOLYLINE"), qsizetype(2));
        QCOMPARE(entities("SPLINE"), qsizetype(0));
        QCOMPARE(run({QStringLiteral("--export"), dxf, QStringLiteral("--dxf-tolerance"), QStringLiteral("0"), example}).exitCode, 2);
        const QString svg = dir.filePath(QStringLiteral("opt.svg"));
        QCOMPARE(run({QStringLiteral("--export"), svg, QStringLiteral("--control-points"), example}).exitCode, 0);
        QFile f(svg);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QVERIFY(f.readAll().contains("id=\"control-points\""));
        // hidden curves: left out unless --curves all
        model::Project project = std::get<io::LoadedProject>(io::loadProject(example)).project;
        project.curves[1].visible = false;
        const QString hidden = dir.filePath(QStringLiteral("hidden.curves"));
        QVERIFY(!io::saveProject(hidden, project));
        auto paths = [&](const QStringList& extra) {
            QStringList args{QStringLiteral("--export"), svg};
            args << extra << hidden;
            run(args);
            QFile g(svg);
            g.open(QIODevice::ReadOnly);
            return g.readAll().count("<path ");
        };
        QCOMPARE(paths({}), qsizetype(1));
        QCOMPARE(paths({QStringLiteral("--curves"), QStringLiteral("all")}), qsizetype(2));
        const QString pdf = dir.filePath(QStringLiteral("opt.pdf"));
        QCOMPARE(run({QStringLiteral("--export"), pdf, QStringLiteral("--page"), QStringLiteral("Letter"), QStringLiteral("--landscape"),
                      QStringLiteral("--fit-to-page"), example}).exitCode, 0);
        QProcess info;
        info.start(QStringLiteral("pdfinfo"), {pdf});
        info.waitForFinished();
        QVERIFY2(info.readAllStandardOutput().contains("792 x 612 pts (letter)"), "a landscape Letter page");
    }

    void everyBadFileExitsWithCodeTwoAndItsMessage()
    {
        const auto cases = curves::test::badFiles();
        QVERIFY(cases.size() >= 25);
        const QString out = dir.filePath(QStringLiteral("never.svg"));
        for (const auto& [name, message] : cases) {
            const QString path = curves::test::badFilePath(name);
            const QByteArray expected = ("curvedesigner: " + path + ": " + message + "\n").toUtf8();
            const Run sample = run({QStringLiteral("--sample"), QStringLiteral("4"), path});
            QCOMPARE(sample.exitCode, 2);
            QCOMPARE(sample.err, expected);
            QCOMPARE(sample.out, QByteArray());
            const Run exported = run({QStringLiteral("--export"), out, path});
            QCOMPARE(exported.exitCode, 2);
            QCOMPARE(exported.err, expected);
            QVERIFY2(!QFile::exists(out), qPrintable(name));
        }
    }

    void badArgumentsExitWithCodeTwo_data()
    {
        QTest::addColumn<QStringList>("arguments");
        QTest::addColumn<QString>("message");
        const QString good = QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/chapter-cubic.curves");
        const QString missing = dir.filePath(QStringLiteral("missing.curves"));
        QTest::newRow("N not a number") << QStringList{QStringLiteral("--sample"), QStringLiteral("x"), good}
                                        << QStringLiteral("--sample: N must be a whole number from 2 to 1000000, got \"x\"");
        QTest::newRow("N too small") << QStringList{QStringLiteral("--sample"), QStringLiteral("1"), good}
                                     << QStringLiteral("--sample: N must be a whole number from 2 to 1000000, got \"1\"");
        QTest::newRow("no file") << QStringList{QStringLiteral("--sample"), QStringLiteral("3")} << QStringLiteral("--sample needs a project file");
        QTest::newRow("two files") << QStringList{QStringLiteral("--sample"), QStringLiteral("3"), good, good}
                                   << QStringLiteral("expected one project file, got 2");
        QTest::newRow("both actions") << QStringList{QStringLiteral("--sample"), QStringLiteral("3"), QStringLiteral("--export"), QStringLiteral("a.svg"), good}
                                      << QStringLiteral("choose one of --sample and --export");
        QTest::newRow("unknown option") << QStringList{QStringLiteral("--sample"), QStringLiteral("3"), QStringLiteral("--frobnicate"), good}
                                        << QStringLiteral("Unknown option 'frobnicate'.");
        QTest::newRow("missing file") << QStringList{QStringLiteral("--sample"), QStringLiteral("3"), missing}
                                      << missing + QStringLiteral(": no such file");
        QTest::newRow("unknown export format") << QStringList{QStringLiteral("--export"), dir.filePath(QStringLiteral("a.xyz")), good}
                                               << dir.filePath(QStringLiteral("a.xyz")) + QStringLiteral(": cannot export to \"xyz\" files; supported: .svg, .pdf, .png, .dxf");
        for (const char* suffix : {"svg", "pdf", "png", "dxf"}) {
            const QString unwritable = dir.filePath(QStringLiteral("no/such/folder/a.") + QLatin1String(suffix));
            QTest::newRow(qPrintable(QStringLiteral("unwritable %1").arg(QLatin1String(suffix))))
                << QStringList{QStringLiteral("--export"), unwritable, good} << unwritable + QStringLiteral(": cannot be written: ");
        }
        const QString pdf = dir.filePath(QStringLiteral("a.pdf"));
        QTest::newRow("bad page") << QStringList{QStringLiteral("--export"), pdf, QStringLiteral("--page"), QStringLiteral("B5"), good}
                                  << QStringLiteral("--page: expected A4, A3, Letter or fit, got \"B5\"");
        QTest::newRow("bad dpi") << QStringList{QStringLiteral("--export"), pdf, QStringLiteral("--dpi"), QStringLiteral("0"), good}
                                 << QStringLiteral("--dpi: expected a number from 1 to 10000, got \"0\"");
        QTest::newRow("bad width") << QStringList{QStringLiteral("--export"), pdf, QStringLiteral("--width"), QStringLiteral("-3"), good}
                                   << QStringLiteral("--width: expected a whole number of pixels from 1 to 100000, got \"-3\"");
        QTest::newRow("bad curves") << QStringList{QStringLiteral("--export"), pdf, QStringLiteral("--curves"), QStringLiteral("some"), good}
                                    << QStringLiteral("--curves: expected visible or all, got \"some\"");
        QTest::newRow("bad view") << QStringList{QStringLiteral("--export"), pdf, QStringLiteral("--view"), QStringLiteral("left"), good}
                                  << QStringLiteral("--view: expected top, front, right or iso, got \"left\"");
        QTest::newRow("view of a DXF") << QStringList{QStringLiteral("--export"), dir.filePath(QStringLiteral("a.dxf")), QStringLiteral("--view"),
                                                      QStringLiteral("front"), good}
                                       << QStringLiteral("--view: a DXF export keeps the true 3-D curves");
    }

    void badArgumentsExitWithCodeTwo()
    {
        QFETCH(QStringList, arguments);
        QFETCH(QString, message);
        const Run r = run(arguments);
        QCOMPARE(r.exitCode, 2);
        QCOMPARE(r.out, QByteArray());
        QVERIFY2(r.err.startsWith(("curvedesigner: " + message).toUtf8()), r.err.constData());
        QCOMPARE(r.err.count('\n'), 1);
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("a.xyz"))));
        QVERIFY(!QFile::exists(dir.filePath(QStringLiteral("a.pdf"))));
    }
};

QTEST_GUILESS_MAIN(Cli)
#include "tst_cli.moc"
