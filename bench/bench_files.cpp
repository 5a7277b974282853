// Writing files of a large drawing (issue 14): a save, each export and the command line's samples
// of one natural spline of N points, to a temporary folder, the disk's sync included. The counter
// peak_per_written_byte is the most the work adds to the process's memory, over the file's size;
// for exports, writer_peak_per_written_byte leaves out what solving the curves for the drawing
// takes by itself (the window holds its solved curves anyway), so it is the writer's own cost.

#include "bench_memory.h"
#include "bench_projects.h"

#include "io/drawing.h"
#include "io/exporter.h"
#include "io/project_file.h"
#include "io/sample_csv.h"

#include <benchmark/benchmark.h>

#include <QFile>
#include <QFileInfo>

#include <algorithm>
#include <functional>

namespace curves::bench {

namespace {

void writeCase(benchmark::State& state, const QString& path, const std::function<bool()>& write,
               const std::function<void()>& solveAlone = {})
{
    for (auto _ : state) {
        if (!write()) {
            state.SkipWithError("the write failed");
            return;
        }
    }
    const double written = double(QFileInfo(path).size());
    state.counters["MB_written"] = written / 1e6;
    const double peak = double(peakExtraBytes([&] { (void)write(); }));
    state.counters["peak_per_written_byte"] = peak / written;
    if (solveAlone)
        state.counters["writer_peak_per_written_byte"] = std::max(0.0, peak - double(peakExtraBytes(solveAlone))) / written;
}

const model::Project& drawing(int n)
{
    static std::map<int, model::Project> cache;
    auto [it, inserted] = cache.try_emplace(n);
    if (inserted)
        it->second = oneCurveProject(BenchKind::NaturalOpen, n);
    return it->second;
}

void BM_Save(benchmark::State& state)
{
    const model::Project& project = drawing(int(state.range(0)));
    const QString path = outputPath(QStringLiteral("saved.curves"));
    writeCase(state, path, [&] { return !io::saveProject(path, project); });
}

void BM_Export(benchmark::State& state, const char* suffix)
{
    const model::Project& project = drawing(int(state.range(0)));
    const QString path = outputPath(QStringLiteral("export.") + QLatin1String(suffix));
    writeCase(
        state, path, [&] { return !io::exportDrawing(project, path, io::ExportOptions{}); },
        [&] { benchmark::DoNotOptimize(io::collectDrawing(project, io::ExportOptions{})); });
}

void BM_SampleCsv(benchmark::State& state)
{
    const model::Project& project = drawing(int(state.range(0)));
    const QString path = outputPath(QStringLiteral("samples.csv"));
    writeCase(state, path, [&] {  // as --sample 2 writes them
        QFile out(path);
        return out.open(QIODevice::WriteOnly) && !io::writeSamples(project, 2, out, path);
    });
}

void sizes(benchmark::internal::Benchmark* b)
{
    for (int n : {1000, 10000, 100000, 1000000})
        b->Arg(n);
    b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(BM_Save)->Name("save")->Apply(sizes);
BENCHMARK_CAPTURE(BM_Export, svg, "svg")->Name("export_svg")->Apply(sizes);
BENCHMARK_CAPTURE(BM_Export, dxf, "dxf")->Name("export_dxf")->Apply(sizes);
BENCHMARK_CAPTURE(BM_Export, pdf, "pdf")->Name("export_pdf")->Apply(sizes);
BENCHMARK(BM_SampleCsv)->Name("sample_csv")->Apply(sizes);

}  // namespace curves::bench
