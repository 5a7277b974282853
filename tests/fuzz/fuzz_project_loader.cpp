// libFuzzer target for the project loader: any bytes either are refused with a message, or load
// into a document that builds, samples and exports without a non-finite number, and that saves
// and loads back to an equal document, saved again to the same bytes. Any other outcome aborts,
// which libFuzzer reports as a crash (docs/fuzzing.md). The reader's fast path must agree with
// the thorough one on every input it accepts.

#include "io/drawing.h"
#include "io/exporter.h"
#include "io/project_fast_reader.h"
#include "io/project_reader.h"
#include "io/project_writer.h"
#include "io/sample_csv.h"

#include "engine/piecewise_curve.h"

#include <QBuffer>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>

using namespace curves;

namespace {

// Keeps each run fast: the limit itself is tested by tst_project_io.
constexpr qint64 fuzzPointLimit = 20'000;

[[noreturn]] void fail(const char* what, const QString& detail = {})
{
    std::fprintf(stderr, "fuzz_project_loader: %s %s\n", what, qPrintable(detail));
    std::abort();
}

bool finite(const engine::Vec3& p)
{
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z());
}

void checkCurvesAreFinite(const model::Project& project)
{
    for (const model::CurveData& c : project.curves) {
        const engine::BuildResult built = engine::PiecewiseCurve::build(c.spec);
        const auto* curve = std::get_if<engine::PiecewiseCurve>(&built);
        if (!curve)
            continue;  // refused by the engine with a message: the window shows why
        for (const engine::CubicBezier& b : curve->bezier())
            if (!finite(b.p0) || !finite(b.c1) || !finite(b.c2) || !finite(b.p3))
                fail("a Bezier control point is not finite in", c.name);
        curve->forEachSample(5, [&](int, double, const engine::Vec3& p) {
            if (!finite(p))
                fail("a sample is not finite in", c.name);
        });
    }
}

void checkOutputs(const model::Project& project)
{
    QBuffer csv;
    csv.open(QIODevice::WriteOnly);
    if (!io::firstUnsolvableCurve(project, QStringLiteral("fuzz"))) {
        if (const auto error = io::writeSamples(project, 3, csv, QStringLiteral("fuzz")))
            fail("sampling a solvable project failed:", error->text());
        if (csv.data().contains("nan") || csv.data().contains("inf"))
            fail("the samples hold a non-finite number");
    }
    io::ExportOptions options;
    options.curves = io::ExportOptions::Curves::All;
    options.controlPoints = true;
    const io::Drawing drawing = io::collectDrawing(project, options);
    // what every exporter draws (the text itself may hold "nan" in a curve's name)
    if (!std::isfinite(drawing.minX) || !std::isfinite(drawing.minY) || !std::isfinite(drawing.maxX) || !std::isfinite(drawing.maxY))
        fail("the drawing's bounds are not finite");
    for (const io::DrawnCurve& c : drawing.curves) {
        for (const engine::CubicBezier& b : c.pieces())
            if (!finite(b.p0) || !finite(b.c1) || !finite(b.c2) || !finite(b.p3))
                fail("an exported piece is not finite in", c.name);
        if (!std::isfinite(c.width))
            fail("an exported width is not finite in", c.name);
    }
    for (const io::ExportFormat format : {io::ExportFormat::Svg, io::ExportFormat::Dxf, io::ExportFormat::Pdf})
        (void)io::exportBytes(drawing, format, options, QStringLiteral("fuzz.") + io::formatSuffix(format));
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray json = QByteArray::fromRawData(reinterpret_cast<const char*>(data), qsizetype(size));
    // the fast path accepts only what the thorough reader accepts without a word, and reads it alike
    const auto fast = io::readWellFormedProject(std::string_view(json.constData(), size), fuzzPointLimit);
    auto first = io::readProjectThoroughly(json, QStringLiteral("fuzz"), fuzzPointLimit);
    if (fast) {
        const auto* thorough = std::get_if<io::LoadedProject>(&first);
        if (!thorough)
            fail("the fast path read a file the thorough reader refuses:", std::get<io::Error>(first).text());
        if (!thorough->warnings.isEmpty())
            fail("the fast path read a file with warnings:", thorough->warnings.join(QLatin1Char('\n')));
        if (!(thorough->project == *fast))
            fail("the fast path read a different document");
    }
    const auto* loaded = std::get_if<io::LoadedProject>(&first);
    if (!loaded) {
        if (std::get<io::Error>(first).message.isEmpty())
            fail("a refusal without a message");
        return 0;
    }
    const model::Project& project = loaded->project;
    checkCurvesAreFinite(project);
    checkOutputs(project);

    const QByteArray saved = io::writeProject(project);
    auto second = io::readProject(saved, QStringLiteral("fuzz-saved"), fuzzPointLimit);
    const auto* reloaded = std::get_if<io::LoadedProject>(&second);
    if (!reloaded)
        fail("the saved document does not load:", std::get<io::Error>(second).text());
    if (!(reloaded->project == project))
        fail("load -> save -> load changed the document");
    if (!reloaded->warnings.isEmpty())
        fail("the saved document has warnings:", reloaded->warnings.join(QLatin1Char('\n')));
    if (io::writeProject(reloaded->project) != saved)
        fail("saving the reloaded document gives different bytes");
    return 0;
}
