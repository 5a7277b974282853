#pragma once
// Reading a project file from the window: off the GUI thread, with a progress dialog and Cancel
// when it takes long (app/background_work.h).

#include "io/project_file.h"

#include <QString>

#include <optional>
#include <variant>

class QWidget;

namespace curves::app {

using LoadResult = std::variant<io::LoadedProject, io::Error>;

// The loaded project or why not; nothing if the user cancelled. `label` names the file.
[[nodiscard]] std::optional<LoadResult> loadWithProgress(QWidget* parent, const QString& path, const QString& label);

}  // namespace curves::app
