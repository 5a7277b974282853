// Our DXF as LibreCAD draws it. The export of resources/examples/bezier-outline.curves is printed
// to PDF by LibreCAD's own `librecad dxf2pdf` (Debian's librecad, offscreen) 2.2 times as large with no
// margins, poppler's pdftocairo turns the PDF into SVG, and our SVG importer reads that back in
// millimetres: with one SPLINE per piece (the default) every anchor of the outline lands within
// 0.02 mm of a point LibreCAD drew (its printing snaps to 1200 dpi: 0.021 mm a dot; printed 2.2
// times as large the worst seen is 0.017 mm), and the true colours and the lineweights arrive.
// With one SPLINE per curve LibreCAD ignores the knots and rounds the corners by 1.1 mm — the
// reason for the default.
// The tools come from .ci/install-deps; a missing tool fails.

#include "io/exporter.h"
#include "io/project_file.h"
#include "io/svg_reader.h"

#include <QFileInfo>
#include <QProcess>
#include <QProcessEnvironment>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>

#include <cmath>

using namespace curves;
using engine::Vec3;

namespace {

constexpr double printScale = 2.2;

struct Drawn {
    std::vector<Vec3> points;  // every point LibreCAD drew, in drawing millimetres
    std::vector<std::pair<QColor, double>> strokes;
};

// LibreCAD's drawing of `dxf`, or an empty one with the reason in `error`.
Drawn drawnByLibreCad(const QString& dxf, const QTemporaryDir& dir, QString& error)
{
    const QString librecad = QStandardPaths::findExecutable(QStringLiteral("librecad"));
    const QString pdftocairo = QStandardPaths::findExecutable(QStringLiteral("pdftocairo"));
    if (librecad.isEmpty() || pdftocairo.isEmpty()) {
        error = QStringLiteral("librecad or pdftocairo is not installed (.ci/install-deps installs them)");
        return {};
    }
    // dxf2pdf writes FILE.pdf beside FILE.dxf (LibreCAD 2.2 ignores -o with a single file)
    const QString pdf = QFileInfo(dxf).path() + QLatin1Char('/') + QFileInfo(dxf).completeBaseName() + QStringLiteral(".pdf");
    const QString svg = dir.filePath(QStringLiteral("drawn.svg"));
    QProcess print;
    QProcessEnvironment env = QProcessEnvironment::systemEnvironment();
    env.insert(QStringLiteral("QT_QPA_PLATFORM"), QStringLiteral("offscreen"));
    env.insert(QStringLiteral("HOME"), dir.path());  // no settings of the user's
    print.setProcessEnvironment(env);
    // LibreCAD snaps what it prints to 1200 dpi (0.021 mm) and 2.2 takes no paper or resolution
    // option: printed 2.2 times as large (on its A4 page), the snapping is 0.0096 drawing mm
    print.start(librecad, {QStringLiteral("dxf2pdf"), QStringLiteral("-s"), QString::number(printScale),
                           QStringLiteral("-f"), QStringLiteral("0,0,0,0"), dxf});
    if (!print.waitForFinished(120000) || !QFile::exists(pdf)) {
        error = QStringLiteral("librecad dxf2pdf failed: ") + QString::fromUtf8(print.readAllStandardError());
        return {};
    }
    if (QProcess::execute(pdftocairo, {QStringLiteral("-svg"), pdf, svg}) != 0) {
        error = QStringLiteral("pdftocairo failed");
        return {};
    }
    io::SvgReadOptions options;
    options.units = model::Units::Millimetres;
    auto read = io::importSvgFile(svg, options);
    if (const auto* e = std::get_if<io::Error>(&read)) {
        error = e->text();
        return {};
    }
    const io::ImportedDrawing& page = std::get<io::ImportedDrawing>(read);
    const double pageHeight = 842.0 / 72.0 * 25.4;  // LibreCAD's default A4 page, in mm: the drawing's origin is its lower left corner
    Drawn out;
    for (const model::CurveData& c : page.curves) {
        for (const Vec3& p : c.spec.points)
            out.points.push_back((p + Vec3(0, pageHeight, 0)) / printScale);
        out.strokes.emplace_back(c.style.color, c.style.width / printScale);  // LibreCAD scales lineweights with the print
    }
    return out;
}

double nearest(const std::vector<Vec3>& points, const Vec3& p)
{
    double best = INFINITY;
    for (const Vec3& q : points)
        best = std::min(best, (q - p).norm());
    return best;
}

}  // namespace

class TestDxfLibreCad : public QObject {
    Q_OBJECT

private slots:
    void corners_colours_and_widths_arrive()
    {
        const QString example = QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/bezier-outline.curves");
        const model::Project project = std::get<io::LoadedProject>(io::loadProject(example)).project;
        QTemporaryDir dir;
        const QString dxf = dir.filePath(QStringLiteral("leaf.dxf"));
        QVERIFY(!io::exportDrawing(project, dxf, {}));
        QString error;
        const Drawn drawn = drawnByLibreCad(dxf, dir, error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        QVERIFY(!drawn.points.empty());
        double worst = 0;
        for (const model::CurveData& c : project.curves)
            for (std::size_t i = 0; i < c.spec.points.size(); i += 3)  // the anchors, corners and smooth ones
                worst = std::max(worst, nearest(drawn.points, c.spec.points[i]));
        // LibreCAD's printing itself is exact to about two of its 1200 dpi dots (0.017 mm seen): within 0.02 mm
        QVERIFY2(worst <= 0.02, qPrintable(QStringLiteral("an anchor is %1 mm from LibreCAD's drawing").arg(worst)));
        for (const model::CurveData& c : project.curves) {
            const bool arrived = std::any_of(drawn.strokes.begin(), drawn.strokes.end(), [&](const auto& s) {
                return s.first == c.style.color && std::abs(s.second - c.style.width) <= 0.01;  // the standard lineweight nearest
            });
            QVERIFY2(arrived, qPrintable(QStringLiteral("%1: colour %2, width %3 mm not drawn").arg(c.name, c.style.color.name()).arg(c.style.width)));
        }
    }

    void oneSplinePerCurveIsRoundedByLibreCad()
    {
        const QString example = QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/bezier-outline.curves");
        const model::Project project = std::get<io::LoadedProject>(io::loadProject(example)).project;
        QTemporaryDir dir;
        const QString dxf = dir.filePath(QStringLiteral("leaf.dxf"));
        io::ExportOptions options;
        options.dxfCurves = io::ExportOptions::DxfCurves::SplinePerCurve;
        QVERIFY(!io::exportDrawing(project, dxf, options));
        QString error;
        const Drawn drawn = drawnByLibreCad(dxf, dir, error);
        QVERIFY2(error.isEmpty(), qPrintable(error));
        double worst = 0;
        for (const model::CurveData& c : project.curves)
            for (std::size_t i = 0; i < c.spec.points.size(); i += 3)
                worst = std::max(worst, nearest(drawn.points, c.spec.points[i]));
        QVERIFY2(worst > 0.1, qPrintable(QStringLiteral("LibreCAD drew every corner within %1 mm").arg(worst)));
    }
};

QTEST_GUILESS_MAIN(TestDxfLibreCad)
#include "tst_dxf_librecad.moc"
