#pragma once
// The window-level benchmarks' documents: one curve of n points of a kind, or m small curves, on
// the benchmarks' smooth random path (bench_data.h), and their files in a temporary folder.

#include "model/project.h"

#include <QString>

namespace curves::bench {

// The kinds drag_step measures, as named in the benchmark ("natural-closed" is the closed natural).
enum class BenchKind { NaturalOpen, NaturalClosed, Function, CatmullRom, Bezier, BSpline, Hobby };
[[nodiscard]] const char* benchKindName(BenchKind kind);

// One curve of about n points (a Bézier curve's count rounded to 3k + 1).
[[nodiscard]] model::Project oneCurveProject(BenchKind kind, int n);
// m curves of 4 to 10 points each, of every interpolating kind in turn, side by side.
[[nodiscard]] model::Project manyCurvesProject(int m);

// The project saved once per process under a temporary folder, by name ("open-1000000.curves").
[[nodiscard]] QString projectFile(const QString& name, const model::Project& project);
// A path in that folder for outputs.
[[nodiscard]] QString outputPath(const QString& name);

}  // namespace curves::bench
