// The chapter's way: assemble the 3-unknowns-per-segment system M a = y (14.3/14.4) and solve it
// with Eigen's dense LU. O(n³); N up to 2000, to show where it stops fitting in a 60 Hz frame.

#include "bench_data.h"

#include "engine/chapter_system.h"

#include <benchmark/benchmark.h>

namespace curves::bench {

namespace {

void denseSolve(benchmark::State& state, bool closed)
{
    const engine::CurveSpec spec = naturalSpec(int(state.range(0)), closed);
    for (auto _ : state) {
        const auto system = engine::chapterSystem(spec, engine::SystemForm::ParameterizedCubic, 1 << 20);
        Eigen::MatrixXd a = engine::solveDense(*system);
        benchmark::DoNotOptimize(a.data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_DenseOpen(benchmark::State& state) { denseSolve(state, false); }
void BM_DenseClosed(benchmark::State& state) { denseSolve(state, true); }

void sizes(benchmark::internal::Benchmark* b)
{
    for (int n : {100, 150, 200, 300, 400, 1000, 2000})
        b->Arg(n);
    b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK(BM_DenseOpen)->Name("natural_open_solve/dense")->Apply(sizes);
BENCHMARK(BM_DenseClosed)->Name("natural_closed_solve/dense")->Apply(sizes);

}  // namespace curves::bench
