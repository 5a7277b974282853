#pragma once
// `--sample` output: CSV with the header "curve,segment,t,x,y" (",z" when any curve is 3-D), N
// samples per segment at t = j / (N - 1), every curve in file order, numbers in shortest
// round-trip form. Values are the engine's exact point(segment, t).

#include "io/io_error.h"
#include "model/project.h"

#include <QIODevice>

#include <optional>

namespace curves::io {

// Writes the samples to `out` in chunks. Fails (writing nothing) if a curve cannot be solved.
[[nodiscard]] std::optional<Error> writeSamples(const model::Project& project, int perSegment, QIODevice& out,
                                                const QString& source);

}  // namespace curves::io
