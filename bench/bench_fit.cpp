// fit/<method>/<N>: fitting N points of a noisy digitised outline (bench/fit_outline.h) within
// 0.05 % of its extent, closed. The target (issue 13): N = 100,000 in at most 0.5 s.

#include "engine/fit.h"
#include "fit_outline.h"

#include <benchmark/benchmark.h>

namespace {

using namespace curves;

template <engine::FitResult (*Fit)(const std::vector<engine::Vec3>&, const engine::FitOptions&)>
void BM_Fit(benchmark::State& state)
{
    const std::vector<engine::Vec3> points = bench::noisyOutline(int(state.range(0)));
    engine::FitOptions options;
    options.tolerance = bench::fitTolerance;
    options.closed = true;
    engine::FitResult result;
    for (auto _ : state) {
        result = Fit(points, options);
        benchmark::DoNotOptimize(result.spec.points.data());
    }
    state.counters["control_points"] = double(result.spec.points.size());
    state.counters["deviation"] = result.maxDeviation;
}

void fitSizes(benchmark::internal::Benchmark* b)
{
    for (int n : {100, 10000, 100000})
        b->Arg(n);
    b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_Fit<engine::fitBezier>)->Name("fit/bezier")->Apply(fitSizes);
BENCHMARK(BM_Fit<engine::fitBSpline>)->Name("fit/bspline")->Apply(fitSizes);

}  // namespace
