#pragma once
// Project files on disk. Loading refuses files over 256 MiB before reading them and reports
// unreadable files with the system's reason. Saving is atomic (QSaveFile): on any failure (full
// disk, no permission) the previous file is left as it was and the reason is returned.

#include "io/chunked_text.h"
#include "io/project_reader.h"

#include <functional>

namespace curves::io {

[[nodiscard]] std::variant<LoadedProject, Error> loadProject(const QString& path);

// Nothing on success.
[[nodiscard]] std::optional<Error> saveProject(const QString& path, const model::Project& project);

// Before a save over `path`: its current contents go to `path` + ".bak", atomically (nothing to
// do when there is no file yet).
[[nodiscard]] std::optional<Error> backUpBeforeSave(const QString& path);

// Writes `data` to `path` atomically; used by every exporter too. Temporary files of earlier
// saves of `path` that were killed (where the file system has no O_TMPFILE, QSaveFile names them
// NAME.XXXXXX) are removed first once they are over 10 minutes old: no live save is that slow.
[[nodiscard]] std::optional<Error> writeFileAtomically(const QString& path, const QByteArray& data);
// The same for text made as it is written (a large project or export), a chunk at a time.
[[nodiscard]] std::optional<Error> writeFileAtomically(const QString& path, const std::function<void(ChunkedText&)>& produce);

// The removal itself; returns how many were removed.
int removeStaleSaveTemporaries(const QString& path);

}  // namespace curves::io
