#pragma once
// Writes a project as JSON (docs/file-format.md): keys in a fixed order, one point per line,
// numbers in their shortest round-trip form, so that reading it back gives the same document bit
// for bit and a diff of two versions of a file shows what changed.

#include "model/project.h"

#include <QByteArray>

namespace curves::io {

[[nodiscard]] QByteArray writeProject(const model::Project& project);

// The shortest decimal that reads back as exactly `v` ("0.1", "2", "1e+12").
[[nodiscard]] QByteArray formatNumber(double v);

}  // namespace curves::io
