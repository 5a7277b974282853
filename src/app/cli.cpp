#include "app/cli.h"

#include "io/project_file.h"
#include "io/sample_csv.h"
#include "io/svg_writer.h"

#include <QCommandLineParser>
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

struct Options {
    QCommandLineOption sample{QStringLiteral("sample"),
                              tr("Write N samples per segment of every curve as CSV to standard output."), tr("N")};
    QCommandLineOption exportTo{QStringLiteral("export"), tr("Export the drawing to OUT (.svg)."), tr("OUT")};
    QCommandLineOption help{{QStringLiteral("h"), QStringLiteral("help")}, tr("Show this help.")};
    QCommandLineOption version{{QStringLiteral("v"), QStringLiteral("version")}, tr("Show the version.")};

    void addTo(QCommandLineParser& p) const
    {
        p.setApplicationDescription(tr("Curve Designer: design spline curves by hand.\n"
                                       "Without options it opens FILE in the designer."));
        p.addOptions({sample, exportTo, help, version});
        p.addPositionalArgument(QStringLiteral("FILE"), tr("A Curve Designer project (.curves)."));
    }
};

std::optional<io::LoadedProject> loadForCli(const QString& path, QIODevice& err)
{
    auto loaded = io::loadProject(path);
    if (const auto* e = std::get_if<io::Error>(&loaded)) {
        say(err, e->text());
        return std::nullopt;
    }
    auto& project = std::get<io::LoadedProject>(loaded);
    if (auto problem = io::firstUnsolvableCurve(project.project, path)) {
        say(err, problem->text());
        return std::nullopt;
    }
    return std::move(project);
}

int sample(const QString& countText, const QString& path, QIODevice& out, QIODevice& err)
{
    bool ok = false;
    const int n = countText.toInt(&ok);
    if (!ok || n < 2 || n > 1'000'000) {
        say(err, tr("--sample: N must be a whole number from 2 to 1000000, got \"%1\"").arg(countText));
        return InvalidInput;
    }
    const auto project = loadForCli(path, err);
    if (!project)
        return InvalidInput;
    for (const QString& w : project->warnings)
        say(err, tr("warning: %1").arg(w));
    if (auto e = io::writeSamples(project->project, n, out, path)) {
        say(err, e->text());
        return InvalidInput;
    }
    return Success;
}

int exportDrawing(const QString& target, const QString& path, QIODevice& err)
{
    const QString suffix = QFileInfo(target).suffix().toLower();
    if (suffix != QStringLiteral("svg")) {
        say(err, tr("%1: cannot export to \"%2\" files; supported: .svg").arg(target, suffix));
        return InvalidInput;
    }
    const auto project = loadForCli(path, err);
    if (!project)
        return InvalidInput;
    for (const QString& w : project->warnings)
        say(err, tr("warning: %1").arg(w));
    if (auto e = io::writeFileAtomically(target, io::svgDocument(project->project))) {
        say(err, e->text());
        return InvalidInput;
    }
    return Success;
}

}  // namespace

bool isHeadless(const QStringList& arguments)
{
    for (const QString& a : arguments.mid(1))
        if (a.startsWith(QLatin1String("--sample")) || a.startsWith(QLatin1String("--export")) ||
            a == QLatin1String("-h") || a == QLatin1String("--help") || a == QLatin1String("-v") ||
            a == QLatin1String("--version"))
            return true;
    return false;
}

int runCli(const QStringList& arguments, QIODevice& out, QIODevice& err)
{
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
        return sample(parser.value(options.sample), files.front(), out, err);
    if (exporting)
        return exportDrawing(parser.value(options.exportTo), files.front(), err);
    say(err, tr("nothing to do: use --sample or --export, or run without options to open the designer"));
    return InvalidInput;
}

}  // namespace curves::app
