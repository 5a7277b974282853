// The engine's own figures: global solves (build() of a chordal natural spline, validation,
// knots, the O(n) solve and the Bézier conversion included), evaluation, the Bézier conversion of
// a local kind (centripetal Catmull-Rom) and flattening.

#include "bench_data.h"

#include "engine/analysis.h"
#include "engine/piecewise_curve.h"

#include <benchmark/benchmark.h>

namespace curves::bench {

namespace {

using engine::PiecewiseCurve;

PiecewiseCurve built(const engine::CurveSpec& spec)
{
    return std::get<PiecewiseCurve>(PiecewiseCurve::build(spec));
}

// The solve as a drag runs it: re-solving in the previous curve's storage, as GSL's init runs
// in its preallocated gsl_interp.
void naturalSolve(benchmark::State& state, bool closed)
{
    const engine::CurveSpec spec = naturalSpec(int(state.range(0)), closed);
    PiecewiseCurve curve = built(spec);
    const int last = int(spec.points.size()) - 1;
    for (auto _ : state) {
        curve = std::get<PiecewiseCurve>(PiecewiseCurve::rebuild(std::move(curve), spec, 0, last).curve);
        benchmark::DoNotOptimize(curve.bezier().data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_NaturalOpenSolve(benchmark::State& state) { naturalSolve(state, false); }
void BM_NaturalClosedSolve(benchmark::State& state) { naturalSolve(state, true); }

// Hobby's spline through the same points, closed or open, rebuilt as a drag rebuilds it (whole:
// hobby.h), to be set beside the natural spline's solve.
void hobbySolve(benchmark::State& state, bool closed)
{
    engine::CurveSpec spec = naturalSpec(int(state.range(0)), closed);
    spec.kind = engine::CurveKind::Hobby;
    spec.dimension = 2;
    for (engine::Vec3& p : spec.points)
        p.z() = 0.0;
    PiecewiseCurve curve = built(spec);
    const int last = int(spec.points.size()) - 1;
    for (auto _ : state) {
        curve = std::get<PiecewiseCurve>(PiecewiseCurve::rebuild(std::move(curve), spec, last / 2, last / 2).curve);
        benchmark::DoNotOptimize(curve.bezier().data());
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_HobbyOpenSolve(benchmark::State& state) { hobbySolve(state, false); }
void BM_HobbyClosedSolve(benchmark::State& state) { hobbySolve(state, true); }

// Sampling along the curve, as painting and --sample do: samplesPerSegment values per segment.
void BM_Eval(benchmark::State& state)
{
    const PiecewiseCurve curve = built(naturalSpec(int(state.range(0)), false));
    for (auto _ : state) {
        double sums[4] = {};  // a few accumulators, so the harness adds no dependency chain
        unsigned k = 0;
        curve.forEachSample(samplesPerSegment, [&](int, double, const engine::Vec3& p) { sums[k++ & 3] += p.x() + p.y(); });
        benchmark::DoNotOptimize(sums);
    }
    state.SetItemsProcessed(state.iterations() * curve.segmentCount() * samplesPerSegment);
}

void BM_Bezier(benchmark::State& state)
{
    engine::CurveSpec spec = naturalSpec(int(state.range(0)), false);
    spec.kind = engine::CurveKind::CatmullRom;
    spec.parameterization = engine::Parameterization::Centripetal;
    for (auto _ : state) {
        engine::BuildResult r = PiecewiseCurve::build(spec);
        benchmark::DoNotOptimize(r);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_Flatten(benchmark::State& state)
{
    const PiecewiseCurve curve = built(naturalSpec(int(state.range(0)), false));
    for (auto _ : state) {
        std::vector<engine::Vec3> line = engine::flatten(curve, 0.01);
        benchmark::DoNotOptimize(line);
    }
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void sizes(benchmark::internal::Benchmark* b)
{
    for (int n : {100, 1000, 10000, 100000, 1000000})
        b->Arg(n);
    b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK(BM_NaturalOpenSolve)->Name("natural_open_solve/engine")->Apply(sizes);
BENCHMARK(BM_NaturalClosedSolve)->Name("natural_closed_solve/engine")->Apply(sizes);
BENCHMARK(BM_HobbyOpenSolve)->Name("hobby_solve/open")->Apply(sizes);
BENCHMARK(BM_HobbyClosedSolve)->Name("hobby_solve/closed")->Apply(sizes);
BENCHMARK(BM_Eval)->Name("eval/engine")->Apply(sizes);
BENCHMARK(BM_Bezier)->Name("bezier/engine")->Apply(sizes);
BENCHMARK(BM_Flatten)->Name("flatten/engine")->Apply(sizes);

}  // namespace curves::bench


