#pragma once
// Reads a project file (JSON, docs/file-format.md) into a model::Project, checking everything:
// JSON syntax (line and column), the format name and version, every field's presence and type,
// finite coordinates within ±1e12, names of at most 1000 characters, at most 10 million points
// and a million curves; before parsing, no deeper nesting than 32 and no string over 16 KiB (so
// hostile text is refused before it costs memory).
// The first problem is reported with its path ("curves[2].points[14][1]"); unknown keys are
// ignored with a warning each. Whether each curve can be solved (the engine's own rules) is not
// checked here: the designer opens such curves and shows why; see firstUnsolvableCurve().

#include "io/io_error.h"
#include "model/project.h"

#include <QByteArray>
#include <QStringList>

#include <optional>
#include <variant>

namespace curves::io {

inline constexpr int supportedVersion = 1;
inline constexpr qint64 maxFileBytes = 256LL * 1024 * 1024;
inline constexpr qint64 maxTotalPoints = 10'000'000;
inline constexpr double maxCoordinate = 1e12;
inline constexpr int maxNameLength = 1000;
inline constexpr double maxStrokeWidth = 1000.0;  // in the document's units
inline constexpr qsizetype maxCurves = 1'000'000;
inline constexpr int maxNestingDepth = 32;           // a project needs 5: curves[i].points[j][k]
inline constexpr qsizetype maxStringBytes = 16384;  // as written, escapes included

struct LoadedProject {
    model::Project project;
    QStringList warnings;  // "shapes.curves: curves[0]: unknown key "colour" ignored"
};

// The point limit is a parameter so tests can check it without a 200 MB file. A well-formed file
// is read by the fast path (project_fast_reader.h); anything else, thoroughly.
[[nodiscard]] std::variant<LoadedProject, Error> readProject(const QByteArray& json, const QString& source,
                                                             qint64 pointLimit = maxTotalPoints);
// The thorough reader alone, every check with its message: what readProject() falls back to.
[[nodiscard]] std::variant<LoadedProject, Error> readProjectThoroughly(const QByteArray& json, const QString& source,
                                                                       qint64 pointLimit = maxTotalPoints);

// The first curve the engine refuses, as a file error ("curves[1].points[4]: x must increase ...").
[[nodiscard]] std::optional<Error> firstUnsolvableCurve(const model::Project& project, const QString& source);

}  // namespace curves::io
