#pragma once
// Writes a project as JSON (docs/file-format.md): keys in a fixed order, one point per line,
// numbers in their shortest round-trip form, so that reading it back gives the same document bit
// for bit and a diff of two versions of a file shows what changed.

#include "io/chunked_text.h"
#include "model/project.h"

#include <QByteArray>

namespace curves::io {

// Into `out` as it goes, flushed at the end (a save streams it to the file).
void writeProject(const model::Project& project, ChunkedText& out);
[[nodiscard]] QByteArray writeProject(const model::Project& project);

// The shortest decimal that reads back as exactly `v` ("0.1", "2", "1e+12"): io/number_text.h.
[[nodiscard]] QByteArray formatNumber(double v);

}  // namespace curves::io
