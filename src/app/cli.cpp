#include "app/cli.h"

#include "io/exporter.h"
#include "io/project_file.h"
#include "io/point_text.h"
#include "io/sample_csv.h"
#include "engine/fit.h"
#include "io/dxf_reader.h"
#include "io/svg_reader.h"

#include <QCommandLineParser>

#include <cmath>

#include <QElapsedTimer>
#include <QLocale>
#include <QCoreApplication>
#include <QFileInfo>
#include <QIODevice>

namespace curves::app {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("Cli", text);
}

void say(QIODevice& err, const QString& message)
{
    err.write((QStringLiteral("curvedesigner: ") + message + QLatin1Char('\n')).toUtf8());
}

// What a long command is doing, for a person watching a terminal: one line per stage with the
// time it took ("curvedesigner: reading big.curves (41.6 MB)... 1.2 s"). Silent when stderr is
// not a terminal, so scripts and logs get only the messages that matter.
class Progress {
public:
    Progress(QIODevice& err, bool enabled) : m_err(enabled ? &err : nullptr) {}
    ~Progress() { end(); }
    Progress(const Progress&) = delete;
    Progress& operator=(const Progress&) = delete;

    void stage(const QString& what)
    {
        end();
        if (!m_err)
            return;
        m_err->write((QStringLiteral("curvedesigner: ") + what + QStringLiteral("... ")).toUtf8());
        m_clock.start();
        m_open = true;
    }
    void end()  // before any other message, so it starts on a line of its own
    {
        if (!m_open)
            return;
        m_err->write(QStringLiteral("%1 s\n").arg(double(m_clock.elapsed()) / 1000.0, 0, 'f', 1).toUtf8());
        m_open = false;
    }

private:
    QIODevice* m_err;
    QElapsedTimer m_clock;
    bool m_open = false;
};

struct Options {
    QCommandLineOption sample{QStringLiteral("sample"),
                              tr("Write N samples per segment of every curve as CSV to standard output."), tr("N")};
    QCommandLineOption exportTo{QStringLiteral("export"), tr("Export the drawing to OUT (.svg, .pdf, .png or .dxf)."), tr("OUT")};
    QCommandLineOption page{QStringLiteral("page"),
                            tr("PDF page: A4, A3, Letter, or fit (a page the size of the drawing; the default)."), tr("PAGE")};
    QCommandLineOption landscape{QStringLiteral("landscape"), tr("PDF: turn the page to landscape.")};
    QCommandLineOption fitToPage{QStringLiteral("fit-to-page"), tr("PDF: scale the drawing to the page instead of 1:1.")};
    QCommandLineOption dpi{QStringLiteral("dpi"), tr("PNG resolution in dots per inch (default 300)."), tr("N")};
    QCommandLineOption width{QStringLiteral("width"), tr("PNG width in pixels (instead of --dpi)."), tr("N")};
    QCommandLineOption curves{QStringLiteral("curves"), tr("Which curves to export: visible (the default) or all."), tr("WHICH")};
    QCommandLineOption controlPoints{QStringLiteral("control-points"), tr("Also draw the control points and polygons.")};
    QCommandLineOption view{QStringLiteral("view"),
                            tr("SVG, PDF, PNG: the side the drawing is seen from: top (x-y, the default), front (x-z), "
                               "right (y-z) or iso (isometric). DXF keeps the true 3-D curves."),
                            tr("VIEW")};
    QCommandLineOption dxfCurves{QStringLiteral("dxf-curves"),
                                 tr("DXF: curves as one SPLINE per piece (pieces, the default: exact in every CAD program), one "
                                    "SPLINE per curve (curve), or a polyline within --dxf-tolerance (polyline)."),
                                 tr("HOW")};
    QCommandLineOption dxfTolerance{QStringLiteral("dxf-tolerance"),
                                    tr("DXF polyline: the largest distance from the curve in mm (default 0.01)."), tr("MM")};
    QCommandLineOption importFrom{QStringLiteral("import"),
                                  tr("Make a project of the curves in IN: the paths and shapes of an SVG file (.svg, at true "
                                     "size), the entities of a DXF file (.dxf), or the points of a text file (.csv, .tsv, .txt: columns x, y[, z]; blank lines "
                                     "or a \"curve\" column part curves); needs --output."),
                                  tr("IN")};
    QCommandLineOption output{QStringLiteral("output"), tr("--import: the project file to write."), tr("OUT")};
    QCommandLineOption kind{QStringLiteral("kind"),
                            tr("--import of points: the kind of the curves (default catmull-rom); with --fit, bezier (the "
                               "default) or bspline."),
                            tr("K")};
    QCommandLineOption fit{QStringLiteral("fit"),
                           tr("--import of points: replace each curve's points by a fitted curve with few control points, "
                              "within TOLERANCE in the file's units."),
                           tr("TOLERANCE")};
    QCommandLineOption help{{QStringLiteral("h"), QStringLiteral("help")}, tr("Show this help.")};
    QCommandLineOption version{{QStringLiteral("v"), QStringLiteral("version")}, tr("Show the version.")};

    void addTo(QCommandLineParser& p) const
    {
        p.setApplicationDescription(tr("Curve Designer: design spline curves by hand.\n"
                                       "Without options it opens FILE in the designer."));
        p.addOptions({sample, exportTo, page, landscape, fitToPage, dpi, width, curves, controlPoints, view, dxfCurves, dxfTolerance,
                      importFrom, output, kind, fit,
                      help, version});
        p.addPositionalArgument(QStringLiteral("FILE"), tr("A Curve Designer project (.curves)."));
    }
};

// The export options the command line asks for, or the message that says which is wrong.
std::variant<io::ExportOptions, QString> exportOptions(const QCommandLineParser& parser, const Options& o)
{
    io::ExportOptions options;
    if (parser.isSet(o.page)) {
        const QString page = parser.value(o.page).toLower();
        if (page == QLatin1String("a4"))
            options.page = io::ExportOptions::Page::A4;
        else if (page == QLatin1String("a3"))
            options.page = io::ExportOptions::Page::A3;
        else if (page == QLatin1String("letter"))
            options.page = io::ExportOptions::Page::Letter;
        else if (page != QLatin1String("fit"))
            return tr("--page: expected A4, A3, Letter or fit, got \"%1\"").arg(parser.value(o.page));
    }
    options.landscape = parser.isSet(o.landscape);
    options.fitToPage = parser.isSet(o.fitToPage);
    if (parser.isSet(o.dpi)) {
        bool ok = false;
        options.dpi = parser.value(o.dpi).toDouble(&ok);
        if (!ok || !(options.dpi >= 1 && options.dpi <= 10000))
            return tr("--dpi: expected a number from 1 to 10000, got \"%1\"").arg(parser.value(o.dpi));
    }
    if (parser.isSet(o.width)) {
        bool ok = false;
        options.pixelWidth = parser.value(o.width).toInt(&ok);
        if (!ok || options.pixelWidth < 1 || options.pixelWidth > 100000)
            return tr("--width: expected a whole number of pixels from 1 to 100000, got \"%1\"").arg(parser.value(o.width));
    }
    if (parser.isSet(o.curves)) {
        const QString which = parser.value(o.curves).toLower();
        if (which == QLatin1String("all"))
            options.curves = io::ExportOptions::Curves::All;
        else if (which != QLatin1String("visible"))
            return tr("--curves: expected visible or all, got \"%1\"").arg(parser.value(o.curves));
    }
    options.controlPoints = parser.isSet(o.controlPoints);
    if (parser.isSet(o.view)) {
        const auto view = engine::standardViewNamed(parser.value(o.view).toLower().toStdString());
        if (!view)
            return tr("--view: expected top, front, right or iso, got \"%1\"").arg(parser.value(o.view));
        if (*view != engine::StandardView::Top && io::exportFormatFor(parser.value(o.exportTo)) == io::ExportFormat::Dxf)
            return tr("--view: a DXF export keeps the true 3-D curves, seen from any side in CAD; "
                      "--view %1 applies to .svg, .pdf and .png").arg(parser.value(o.view));
        options.view = *view;
    }
    if (parser.isSet(o.dxfCurves)) {
        const QString how = parser.value(o.dxfCurves).toLower();
        if (how == QLatin1String("pieces"))
            options.dxfCurves = io::ExportOptions::DxfCurves::SplinePerPiece;
        else if (how == QLatin1String("curve"))
            options.dxfCurves = io::ExportOptions::DxfCurves::SplinePerCurve;
        else if (how == QLatin1String("polyline"))
            options.dxfCurves = io::ExportOptions::DxfCurves::Polyline;
        else
            return tr("--dxf-curves: expected pieces, curve or polyline, got \"%1\"").arg(parser.value(o.dxfCurves));
    }
    if (parser.isSet(o.dxfTolerance)) {
        bool ok = false;
        options.dxfToleranceMm = parser.value(o.dxfTolerance).toDouble(&ok);
        if (!ok || !(options.dxfToleranceMm >= 1e-6 && options.dxfToleranceMm <= 100))
            return tr("--dxf-tolerance: expected millimetres from 0.000001 to 100, got \"%1\"").arg(parser.value(o.dxfTolerance));
    }
    return options;
}

// The project, refused (with its message) if any curve cannot be solved; warnings are passed on.
std::optional<io::LoadedProject> loadForCli(const QString& path, QIODevice& err, Progress& progress)
{
    progress.stage(tr("reading %1 (%2)").arg(QFileInfo(path).fileName(), QLocale::system().formattedDataSize(QFileInfo(path).size())));
    auto loaded = io::loadProject(path);
    progress.end();
    if (const auto* e = std::get_if<io::Error>(&loaded)) {
        say(err, e->text());
        return std::nullopt;
    }
    auto& project = std::get<io::LoadedProject>(loaded);
    if (auto problem = io::firstUnsolvableCurve(project.project, path)) {
        say(err, problem->text());
        return std::nullopt;
    }
    for (const QString& w : project.warnings)
        say(err, tr("warning: %1").arg(w));
    return std::move(project);
}

int sample(const QString& countText, const QString& path, QIODevice& out, QIODevice& err, Progress& progress)
{
    bool ok = false;
    const int n = countText.toInt(&ok);
    if (!ok || n < 2 || n > 1'000'000) {
        say(err, tr("--sample: N must be a whole number from 2 to 1000000, got \"%1\"").arg(countText));
        return InvalidInput;
    }
    const auto project = loadForCli(path, err, progress);
    if (!project)
        return InvalidInput;
    progress.stage(tr("solving and sampling"));
    const auto e = io::writeSamples(project->project, n, out, path);
    progress.end();
    if (e) {
        say(err, e->text());
        return InvalidInput;
    }
    return Success;
}

int exportDrawing(const QString& target, const QString& path, const io::ExportOptions& options, QIODevice& err, Progress& progress)
{
    if (!io::exportFormatFor(target)) {
        say(err, tr("%1: cannot export to \"%2\" files; supported: .svg, .pdf, .png, .dxf")
                     .arg(target, QFileInfo(target).suffix()));
        return InvalidInput;
    }
    const auto project = loadForCli(path, err, progress);
    if (!project)
        return InvalidInput;
    progress.stage(tr("exporting %1").arg(QFileInfo(target).fileName()));
    const auto e = io::exportDrawing(project->project, target, options, path);
    progress.end();
    if (e) {
        say(err, e->text());
        return InvalidInput;
    }
    return Success;
}

bool isDrawingFile(const QString& path)
{
    return path.endsWith(QLatin1String(".svg"), Qt::CaseInsensitive) || path.endsWith(QLatin1String(".dxf"), Qt::CaseInsensitive);
}

// The curves of an SVG or DXF file in its own units; a part the file has wrong fails the import,
// one that draws no curves (text, an image) is said on stderr.
std::variant<model::Project, io::Error> drawingProject(const QString& in, const std::optional<QString>& kindName, QIODevice& err)
{
    if (kindName)
        return io::Error{{}, tr("--kind"), tr("the curves of an SVG or DXF file keep their own kinds; --kind is for points files")};
    auto imported = in.endsWith(QLatin1String(".dxf"), Qt::CaseInsensitive) ? io::importDxfFile(in) : io::importSvgFile(in);
    if (auto* e = std::get_if<io::Error>(&imported)) {
        e->source = in;  // as the user typed it
        return std::move(*e);
    }
    io::ImportedDrawing& d = std::get<io::ImportedDrawing>(imported);
    if (const io::ImportNote* e = d.firstError())
        return io::Error{in, e->location, e->message};
    for (const io::ImportNote& n : d.notes)
        say(err, in + QStringLiteral(": ") + n.text());
    model::Project project;
    project.title = d.title;
    project.units = d.units;
    project.curves = std::move(d.curves);
    return project;
}

std::variant<model::Project, io::Error> pointsProject(const QString& in, const std::optional<QString>& kindName,
                                                      const std::optional<double>& fitTolerance)
{
    const QString name = kindName.value_or(fitTolerance ? QStringLiteral("bezier") : QStringLiteral("catmull-rom"));
    const auto kind = engine::kindFromName(name.toLower().toStdString());
    if (!kind)
        return io::Error{{}, tr("--kind"), tr("unknown kind \"%1\"").arg(name)};
    if (fitTolerance && *kind != engine::CurveKind::Bezier && *kind != engine::CurveKind::BSpline)
        return io::Error{{}, tr("--kind"), tr("--fit makes bezier or b-spline curves, not %1").arg(name)};
    auto imported = io::importPointsFile(in, fitTolerance ? engine::CurveKind::CatmullRom : *kind);
    if (auto* e = std::get_if<io::Error>(&imported))
        return std::move(*e);
    model::Project project;
    project.curves = std::get<std::vector<model::CurveData>>(std::move(imported));
    if (fitTolerance)
        for (model::CurveData& c : project.curves) {
            engine::FitOptions options;
            options.tolerance = *fitTolerance;
            options.closed = c.spec.closed;
            engine::FitResult fit = *kind == engine::CurveKind::Bezier ? engine::fitBezier(c.spec.points, options)
                                                                       : engine::fitBSpline(c.spec.points, options);
            if (fit.spec.points.empty())
                return io::Error{in, c.name, tr("too few points to fit")};
            c.spec = std::move(fit.spec);
        }
    return project;
}

int importFile(const QString& in, const QString& out, const std::optional<QString>& kindName, const std::optional<double>& fit,
               QIODevice& err, Progress& progress)
{
    if (!out.endsWith(QLatin1String(".curves"))) {
        say(err, tr("--output: expected a project file ending in .curves, got \"%1\"").arg(out));
        return InvalidInput;
    }
    progress.stage(tr("reading %1").arg(QFileInfo(in).fileName()));
    if (fit && isDrawingFile(in)) {
        say(err, tr("--fit: fits the points of a points file; the curves of an SVG or DXF file are already few"));
        return InvalidInput;
    }
    auto imported = isDrawingFile(in) ? drawingProject(in, kindName, err) : pointsProject(in, kindName, fit);
    progress.end();
    if (const auto* e = std::get_if<io::Error>(&imported)) {
        say(err, e->text());
        return InvalidInput;
    }
    const model::Project& project = std::get<model::Project>(imported);
    if (project.curves.empty()) {
        say(err, tr("%1: no curves to import").arg(QFileInfo(in).fileName()));
        return InvalidInput;
    }
    if (auto problem = io::firstUnsolvableCurve(project, in)) {  // a Bézier needs 3k+1 points, a graph increasing x
        say(err, problem->text());
        return InvalidInput;
    }
    if (const auto e = io::saveProject(out, project)) {
        say(err, e->text());
        return InvalidInput;
    }
    return Success;
}

}  // namespace

bool needsGuiApplication(const QStringList& arguments)
{
    for (int i = 1; i < arguments.size(); ++i) {
        const QString& a = arguments[i];
        QString target;
        if (a == QLatin1String("--export") && i + 1 < arguments.size())
            target = arguments[i + 1];
        else if (a.startsWith(QLatin1String("--export=")))
            target = a.mid(9);
        if (const auto format = io::exportFormatFor(target))
            return io::needsGui(*format);
    }
    return false;
}

bool isHeadless(const QStringList& arguments)
{
    for (const QString& a : arguments.mid(1))
        if (a.startsWith(QLatin1String("--sample")) || a.startsWith(QLatin1String("--export")) || a.startsWith(QLatin1String("--import")) ||
            a == QLatin1String("-h") || a == QLatin1String("--help") || a == QLatin1String("-v") ||
            a == QLatin1String("--version"))
            return true;
    return false;
}

int runCli(const QStringList& arguments, QIODevice& out, QIODevice& err, bool showProgress)
{
    Progress progress(err, showProgress);
    QCommandLineParser parser;
    const Options options;
    options.addTo(parser);
    if (!parser.parse(arguments)) {
        say(err, parser.errorText());
        return InvalidInput;
    }
    if (parser.isSet(options.help)) {
        out.write(parser.helpText().toUtf8());
        return Success;
    }
    if (parser.isSet(options.version)) {
        out.write(QStringLiteral("curvedesigner %1\n").arg(QCoreApplication::applicationVersion()).toUtf8());
        return Success;
    }
    const QStringList files = parser.positionalArguments();
    if (parser.isSet(options.importFrom)) {
        if (!parser.isSet(options.output) || !files.isEmpty() || parser.isSet(options.sample) || parser.isSet(options.exportTo)) {
            say(err, tr("--import IN needs --output OUT.curves, and no other file or action"));
            return InvalidInput;
        }
        std::optional<double> fit;
        if (parser.isSet(options.fit)) {
            bool ok = false;
            fit = parser.value(options.fit).toDouble(&ok);
            if (!ok || !(*fit > 0) || !std::isfinite(*fit)) {
                say(err, tr("--fit: expected a tolerance above 0, got \"%1\"").arg(parser.value(options.fit)));
                return InvalidInput;
            }
        }
        return importFile(parser.value(options.importFrom), parser.value(options.output),
                          parser.isSet(options.kind) ? std::optional(parser.value(options.kind)) : std::nullopt, fit, err, progress);
    }
    const bool sampling = parser.isSet(options.sample), exporting = parser.isSet(options.exportTo);
    if (sampling && exporting) {
        say(err, tr("choose one of --sample and --export"));
        return InvalidInput;
    }
    if (files.size() != 1) {
        say(err, files.isEmpty() ? tr("%1 needs a project file").arg(sampling ? tr("--sample") : tr("--export"))
                                 : tr("expected one project file, got %1").arg(files.size()));
        return InvalidInput;
    }
    if (sampling)
        return sample(parser.value(options.sample), files.front(), out, err, progress);
    if (exporting) {
        const auto exportOptions_ = exportOptions(parser, options);
        if (const auto* message = std::get_if<QString>(&exportOptions_)) {
            say(err, *message);
            return InvalidInput;
        }
        return exportDrawing(parser.value(options.exportTo), files.front(), std::get<io::ExportOptions>(exportOptions_), err, progress);
    }
    say(err, tr("nothing to do: use --sample, --export or --import, or run without options to open the designer"));
    return InvalidInput;
}

}  // namespace curves::app
