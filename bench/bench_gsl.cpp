// GSL's cubic splines on the same data: one gsl_interp per coordinate over the chordal knots
// (gsl_interp_cspline, gsl_interp_cspline_periodic with the closing point repeated). The knots
// are computed inside the timed loop for both libraries; GSL's allocation is not timed.

#include "bench_data.h"

#include <benchmark/benchmark.h>

#if CURVES_HAVE_GSL
#include "engine/piecewise_curve.h"

#include <gsl/gsl_interp.h>

#include <algorithm>
#include <chrono>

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

// The ratio taken so it can be trusted on a shared machine: each iteration times one engine
// re-solve and one GSL init back to back (their order alternating), so both see the same machine
// state, and the counters give the median of the per-pair ratios and their spread (10th and 90th
// percentiles). The reported time is the engine's.
void interleaved(benchmark::State& state, bool closed)
{
    const engine::CurveSpec spec = naturalSpec(int(state.range(0)), closed);
    engine::PiecewiseCurve curve = std::get<engine::PiecewiseCurve>(engine::PiecewiseCurve::build(spec));
    const int last = int(spec.points.size()) - 1;
    const Coordinates c = split(spec.points, closed);
    const gsl_interp_type* type = closed ? gsl_interp_cspline_periodic : gsl_interp_cspline;
    gsl_interp* ix = gsl_interp_alloc(type, c.x.size());
    gsl_interp* iy = gsl_interp_alloc(type, c.y.size());
    using Clock = std::chrono::steady_clock;
    auto engineSolve = [&] {
        const auto t0 = Clock::now();
        curve = std::get<engine::PiecewiseCurve>(engine::PiecewiseCurve::rebuild(std::move(curve), spec, 0, last).curve);
        benchmark::DoNotOptimize(curve.bezier().data());
        return std::chrono::duration<double>(Clock::now() - t0).count();
    };
    auto gslInit = [&] {
        const auto t0 = Clock::now();
        const std::vector<double> u = chordalKnots(spec.points, closed);
        gsl_interp_init(ix, u.data(), c.x.data(), c.x.size());
        gsl_interp_init(iy, u.data(), c.y.data(), c.y.size());
        benchmark::ClobberMemory();
        return std::chrono::duration<double>(Clock::now() - t0).count();
    };
    std::vector<double> ratios;
    bool engineFirst = true;
    for (auto _ : state) {
        double ours = 0.0, theirs = 0.0;
        if (engineFirst) {
            ours = engineSolve();
            theirs = gslInit();
        } else {
            theirs = gslInit();
            ours = engineSolve();
        }
        engineFirst = !engineFirst;
        ratios.push_back(ours / theirs);
        state.SetIterationTime(ours);
    }
    gsl_interp_free(ix);
    gsl_interp_free(iy);
    std::sort(ratios.begin(), ratios.end());
    auto at = [&](double q) { return ratios.empty() ? 0.0 : ratios[std::size_t(q * double(ratios.size() - 1))]; };
    state.counters["ratio"] = at(0.5);
    state.counters["ratio_p10"] = at(0.1);
    state.counters["ratio_p90"] = at(0.9);
}

void BM_RatioOpen(benchmark::State& state) { interleaved(state, false); }
void BM_RatioClosed(benchmark::State& state) { interleaved(state, true); }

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
BENCHMARK(BM_RatioOpen)->Name("natural_open_solve/ratio")->Apply(sizes)->UseManualTime();
BENCHMARK(BM_RatioClosed)->Name("natural_closed_solve/ratio")->Apply(sizes)->UseManualTime();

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
