// Window-level cases (issue 14): what a user waits for, through the real classes. A drag step is
// one move of one point as the canvas makes it (the drag's command, the engine's update, the
// scene's items, the event loop's repaint of the view, here the offscreen platform's image);
// opening is reading, parsing, checking, solving and the first paint. Names are <case>/<N> or
// <case>/<kind>/<N>; counters give the memory each case adds (docs/performance.md).

#include "bench_memory.h"
#include "bench_projects.h"

#include "io/project_file.h"
#include "model/point_drag.h"
#include "view/curve_scene.h"
#include "view/curve_view.h"

#include <benchmark/benchmark.h>

#include <QApplication>
#include <QEvent>

#include <memory>

namespace curves::bench {

namespace {

// Counts the viewport's paint events: a case that claims to repaint shows that it did.
class PaintCounter final : public QObject {
public:
    int paints = 0;

protected:
    bool eventFilter(QObject* watched, QEvent* event) override
    {
        if (event->type() == QEvent::Paint)
            ++paints;
        return QObject::eventFilter(watched, event);
    }
};

// The document and its canvas, as the main window holds them, in a window of a typical size.
struct Canvas {
    model::Document document;
    model::Editor editor{document};
    model::Selection selection{document};
    view::CurveScene scene{document, editor, selection};
    view::CurveView view{&scene};
    PaintCounter counter;

    Canvas()
    {
        view.resize(1280, 800);
        view.viewport()->installEventFilter(&counter);
        view.show();
    }
    void open(model::Project project)
    {
        document.reset(std::move(project));
        if (document.curveCount() > 0)
            selection.setCurrentCurve(document.curveAt(document.curveCount() / 2).id);
        view.zoomToFit();
        settle();
    }
    void settle()  // what the event loop does before the next mouse move: repaint
    {
        QApplication::processEvents();
        QApplication::sendPostedEvents();
    }
};

void sizes(benchmark::internal::Benchmark* b)
{
    for (int n : {1000, 10000, 100000, 1000000})
        b->Arg(n);
    b->Unit(benchmark::kMillisecond);
}

// One point of a curve moved back and forth by a small step, live, as a drag moves it.
void dragSteps(benchmark::State& state, Canvas& canvas, model::CurveId id, int index)
{
    std::unique_ptr<model::PointDrag> drag = canvas.editor.beginPointDrag(id, {index});
    const engine::Vec3 start = drag->starts().front();
    const int paintsBefore = canvas.counter.paints;
    std::int64_t k = 0;
    for (auto _ : state) {
        const double step = (k++ % 2 == 0) ? 0.5 : -0.25;
        drag->moveTo({start + engine::Vec3(step, step, 0.0)});
        canvas.settle();
    }
    state.counters["paints_per_step"] = double(canvas.counter.paints - paintsBefore) / double(k);
    drag->cancel();
}

void BM_DragStep(benchmark::State& state, BenchKind kind)
{
    const int n = int(state.range(0));
    Canvas canvas;
    canvas.open(oneCurveProject(kind, n));
    const model::CurveData& c = canvas.document.curveAt(0);
    int index = int(c.spec.points.size()) / 2;
    if (kind == BenchKind::Bezier)
        index -= index % 3;  // an anchor
    dragSteps(state, canvas, c.id, index);
}

void BM_DragStepManyCurves(benchmark::State& state)
{
    const int m = int(state.range(0));
    Canvas canvas;
    canvas.open(manyCurvesProject(m));
    const model::CurveData& c = canvas.document.curveAt(m / 2);
    dragSteps(state, canvas, c.id, 1);
}

// The reference for the one above: the same curve dragged at the same zoom with the drawing's
// first and last curves alone beside it (they keep zoom-to-fit where it was), no others.
void BM_DragStepLoneCurve(benchmark::State& state)
{
    const int m = int(state.range(0));
    model::Project many = manyCurvesProject(m);
    model::Project lone;
    for (int row : {0, m / 2, m - 1})
        lone.curves.push_back(many.curves[std::size_t(row)]);
    Canvas canvas;
    canvas.open(lone);
    dragSteps(state, canvas, canvas.document.curveAt(1).id, 1);
}

// The same drag at an editing zoom (the dragged curve and its neighbours filling the view):
// what the step costs beyond the curves it repaints, which at zoom-to-fit of 1e5 curves are
// hundreds under the few pixels a small curve covers.
void BM_DragStepManyCurvesZoomed(benchmark::State& state)
{
    const int m = int(state.range(0));
    Canvas canvas;
    canvas.open(manyCurvesProject(m));
    const model::CurveData& c = canvas.document.curveAt(m / 2);
    const engine::Vec3 at = c.spec.points.front();
    // 8 px a unit, a few curves across, zoomed about the curve as the wheel zooms
    canvas.view.zoomAt(canvas.view.mapFromScene(QPointF(at.x(), -at.y())), 8.0 / canvas.view.zoom());
    canvas.settle();
    dragSteps(state, canvas, c.id, 1);
}

void BM_PaintFit(benchmark::State& state)
{
    Canvas canvas;
    canvas.open(oneCurveProject(BenchKind::NaturalOpen, int(state.range(0))));
    canvas.selection.setCurrentCurve({});  // the drawing as a whole, no curve's handles
    canvas.settle();
    for (auto _ : state)
        canvas.view.viewport()->repaint();
}

// The window on a saved project: read, parsed, checked, solved and painted once.
std::unique_ptr<Canvas> openedCanvas(const QString& path)
{
    auto canvas = std::make_unique<Canvas>();
    auto loaded = io::loadProject(path);
    auto* project = std::get_if<io::LoadedProject>(&loaded);
    if (!project)
        return nullptr;
    canvas->open(std::move(project->project));
    return canvas;
}

// Opening a project, with how much it adds to the process while open (kept) and at its peak.
void openFile(benchmark::State& state, const QString& path, double perUnit, const char* unit)
{
    for (auto _ : state) {
        std::unique_ptr<Canvas> canvas = openedCanvas(path);
        if (!canvas) {
            state.SkipWithError("the benchmark's project does not load");
            return;
        }
        state.PauseTiming();
        canvas.reset();
        state.ResumeTiming();
    }
    const MemoryUse use = memoryUse([&path] { (void)openedCanvas(path).release(); });  // kept open: the child exits
    state.counters[std::string("bytes_per_") + unit] = double(use.kept) / perUnit;
    state.counters[std::string("peak_bytes_per_") + unit] = double(use.peak) / perUnit;
}

void BM_Open(benchmark::State& state)
{
    const int n = int(state.range(0));
    const QString path = projectFile(QStringLiteral("open-%1.curves").arg(n), oneCurveProject(BenchKind::NaturalOpen, n));
    openFile(state, path, double(n), "point");
}

void BM_OpenCurves(benchmark::State& state)
{
    const int m = int(state.range(0));
    const QString path = projectFile(QStringLiteral("curves-%1.curves").arg(m), manyCurvesProject(m));
    openFile(state, path, double(m), "curve");
}

// An import of M small curves into the open window, as File ▸ Import adds them: one undo step
// (Editor::addCurves), every curve's item and row made (nothing per curve may cost O(M)).
void BM_ImportCurves(benchmark::State& state)
{
    const int m = int(state.range(0));
    const model::Project imported = manyCurvesProject(m);
    for (auto _ : state) {
        state.PauseTiming();
        auto canvas = std::make_unique<Canvas>();
        canvas->open(oneCurveProject(BenchKind::CatmullRom, 100));
        std::vector<model::CurveData> curves = imported.curves;
        state.ResumeTiming();
        canvas->editor.addCurves(std::move(curves), QStringLiteral("Import"));
        canvas->settle();
        state.PauseTiming();
        canvas.reset();
        state.ResumeTiming();
    }
}

// Leaving a project of M small curves: another file opened in its window (the document reset,
// every item of the old one deleted) and the window closed.
void BM_ReplaceCurves(benchmark::State& state)
{
    const int m = int(state.range(0));
    const model::Project many = manyCurvesProject(m), small = oneCurveProject(BenchKind::CatmullRom, 100);
    for (auto _ : state) {
        state.PauseTiming();
        auto canvas = std::make_unique<Canvas>();
        canvas->open(many);
        state.ResumeTiming();
        canvas->open(small);
        state.PauseTiming();
        canvas.reset();
        state.ResumeTiming();
    }
}

void BM_CloseCurves(benchmark::State& state)
{
    const int m = int(state.range(0));
    const model::Project many = manyCurvesProject(m);
    for (auto _ : state) {
        state.PauseTiming();
        auto canvas = std::make_unique<Canvas>();
        canvas->open(many);
        state.ResumeTiming();
        canvas.reset();
    }
}

void curveCounts(benchmark::internal::Benchmark* b)
{
    for (int m : {1000, 10000, 100000})
        b->Arg(m);
    b->Unit(benchmark::kMillisecond);
}

}  // namespace

BENCHMARK_CAPTURE(BM_DragStep, natural, BenchKind::NaturalOpen)->Name("drag_step/natural")->Apply(sizes);
BENCHMARK_CAPTURE(BM_DragStep, natural_closed, BenchKind::NaturalClosed)->Name("drag_step/natural-closed")->Apply(sizes);
BENCHMARK_CAPTURE(BM_DragStep, function, BenchKind::Function)->Name("drag_step/function")->Apply(sizes);
BENCHMARK_CAPTURE(BM_DragStep, catmull_rom, BenchKind::CatmullRom)->Name("drag_step/catmull-rom")->Apply(sizes);
BENCHMARK_CAPTURE(BM_DragStep, bezier, BenchKind::Bezier)->Name("drag_step/bezier")->Apply(sizes);
BENCHMARK_CAPTURE(BM_DragStep, bspline, BenchKind::BSpline)->Name("drag_step/bspline")->Apply(sizes);
BENCHMARK_CAPTURE(BM_DragStep, hobby, BenchKind::Hobby)->Name("drag_step/hobby")->Apply(sizes);
BENCHMARK(BM_DragStepManyCurvesZoomed)->Name("drag_step/many-curves-zoomed")->Apply(curveCounts);
BENCHMARK(BM_DragStepManyCurves)->Name("drag_step/many-curves")->Apply(curveCounts);
BENCHMARK(BM_DragStepLoneCurve)->Name("drag_step/lone-curve")->Apply(curveCounts);
BENCHMARK(BM_PaintFit)->Name("paint_fit")->Apply(sizes);
BENCHMARK(BM_Open)->Name("open")->Apply(sizes);
BENCHMARK(BM_OpenCurves)->Name("open_curves")->Apply(curveCounts);
BENCHMARK(BM_ImportCurves)->Name("import_curves")->Apply(curveCounts);
BENCHMARK(BM_ReplaceCurves)->Name("replace_curves")->Apply(curveCounts);
BENCHMARK(BM_CloseCurves)->Name("close_curves")->Apply(curveCounts);

}  // namespace curves::bench
