// The benchmark's main: Google Benchmark's, inside a QApplication on the offscreen platform, as
// the window-level cases (bench_app.cpp) paint real widgets; its heap set up as the program's
// (app/huge_page_heap.h).

#include "app/huge_page_heap.h"

#include <benchmark/benchmark.h>

#include <QApplication>

int main(int argc, char** argv)
{
    curves::app::startWithHugePageHeap(argv);  // as the program starts: what a user's open costs
    if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
        qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
