// GSL's cubic splines on the same data: one gsl_interp per coordinate over the chordal knots
// (gsl_interp_cspline, gsl_interp_cspline_periodic with the closing point repeated). The knots
// are computed inside the timed loop for both libraries; GSL's allocation is not timed.

#include "bench_data.h"

#include <benchmark/benchmark.h>

#if CURVES_HAVE_GSL
#include <gsl/gsl_interp.h>

namespace curves::bench {

namespace {

struct Coordinates {
    std::vector<double> x, y;
};

Coordinates split(const std::vector<engine::Vec3>& points, bool closed)
{
    Coordinates c;
    for (const engine::Vec3& p : points) {
        c.x.push_back(p.x());
        c.y.push_back(p.y());
    }
    if (closed) {
        c.x.push_back(points.front().x());
        c.y.push_back(points.front().y());
    }
    return c;
}

void gslSolve(benchmark::State& state, bool closed)
{
    const auto& points = smoothPath(int(state.range(0)));
    const Coordinates c = split(points, closed);
    const gsl_interp_type* type = closed ? gsl_interp_cspline_periodic : gsl_interp_cspline;
    gsl_interp* ix = gsl_interp_alloc(type, c.x.size());
    gsl_interp* iy = gsl_interp_alloc(type, c.y.size());
    for (auto _ : state) {
        const std::vector<double> u = chordalKnots(points, closed);
        gsl_interp_init(ix, u.data(), c.x.data(), c.x.size());
        gsl_interp_init(iy, u.data(), c.y.data(), c.y.size());
        benchmark::ClobberMemory();
    }
    gsl_interp_free(ix);
    gsl_interp_free(iy);
    state.SetItemsProcessed(state.iterations() * state.range(0));
}

void BM_GslOpen(benchmark::State& state) { gslSolve(state, false); }
void BM_GslClosed(benchmark::State& state) { gslSolve(state, true); }

void BM_GslEval(benchmark::State& state)
{
    const auto& points = smoothPath(int(state.range(0)));
    const Coordinates c = split(points, false);
    const std::vector<double> u = chordalKnots(points, false);
    gsl_interp* ix = gsl_interp_alloc(gsl_interp_cspline, c.x.size());
    gsl_interp* iy = gsl_interp_alloc(gsl_interp_cspline, c.y.size());
    gsl_interp_init(ix, u.data(), c.x.data(), c.x.size());
    gsl_interp_init(iy, u.data(), c.y.data(), c.y.size());
    gsl_interp_accel* acc = gsl_interp_accel_alloc();
    const std::size_t segments = u.size() - 1;
    std::vector<double> ts;  // the parameters forEachSample uses: k / (samplesPerSegment - 1)
    for (int k = 0; k < samplesPerSegment; ++k)
        ts.push_back(double(k) / double(samplesPerSegment - 1));
    for (auto _ : state) {
        double sums[4] = {};  // as in eval/engine
        unsigned j = 0;
        for (std::size_t s = 0; s < segments; ++s)
            for (double t : ts) {
                const double at = u[s] + (u[s + 1] - u[s]) * t;
                sums[j++ & 3] += gsl_interp_eval(ix, u.data(), c.x.data(), at, acc) + gsl_interp_eval(iy, u.data(), c.y.data(), at, acc);
            }
        benchmark::DoNotOptimize(sums);
    }
    gsl_interp_accel_free(acc);
    gsl_interp_free(ix);
    gsl_interp_free(iy);
    state.SetItemsProcessed(state.iterations() * std::int64_t(segments) * samplesPerSegment);
}

void sizes(benchmark::internal::Benchmark* b)
{
    for (int n : {100, 1000, 10000, 100000, 1000000})
        b->Arg(n);
    b->Unit(benchmark::kMicrosecond);
}

}  // namespace

BENCHMARK(BM_GslOpen)->Name("natural_open_solve/gsl")->Apply(sizes);
BENCHMARK(BM_GslClosed)->Name("natural_closed_solve/gsl")->Apply(sizes);
BENCHMARK(BM_GslEval)->Name("eval/gsl")->Apply(sizes);

}  // namespace curves::bench

#else
namespace {
// Reported once when the benchmark starts, so a run without GSL says why its figures are missing.
const bool gslNotice = [] {
    benchmark::AddCustomContext("gsl", "not built: install libgsl-dev and reconfigure for the gsl comparison");
    return true;
}();
}  // namespace
#endif
