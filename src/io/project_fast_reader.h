#pragma once
// The project reader's fast path: one pass over the bytes, numbers by std::from_chars (correctly
// rounded, the fast_float algorithm in libstdc++), points straight into the curves' vectors, no
// JSON tree. It accepts only files the full reader (project_reader.h) accepts without a word: on
// anything else, a syntax error, an unknown key, a duplicate, a value out of range, even an
// unusual but valid spelling, it gives nothing and readProject() reads the file again the thorough
// way, for the exact message. So its result, when there is one, is the full reader's, bit for bit
// (tst_project_fast_reader and the loader's fuzz target compare the two).

#include "model/project.h"

#include <QtGlobal>

#include <optional>
#include <string_view>

namespace curves::io {

[[nodiscard]] std::optional<model::Project> readWellFormedProject(std::string_view json, qint64 pointLimit);

}  // namespace curves::io
