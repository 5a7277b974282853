#include "app/project_loading.h"

#include "app/background_work.h"

#include <QCoreApplication>

namespace curves::app {

std::optional<LoadResult> loadWithProgress(QWidget* parent, const QString& path, const QString& label)
{
    return runWithProgress<LoadResult>(parent, QCoreApplication::translate("MainWindow", "Opening %1…").arg(label),
                                       [path] { return io::loadProject(path); });
}

}  // namespace curves::app
