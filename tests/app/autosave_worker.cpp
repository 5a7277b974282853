// Helper process of tst_autosave: a designer window (offscreen) that opens FILE, adds a curve the
// test recognises, autosaves, prints "autosaved", and then runs until it is killed.
//   autosave_worker APPLICATION-NAME FILE
// The application name is the test's, so both find the same recovery store (QStandardPaths'
// test mode).

#include "app/autosaver.h"
#include "app/main_window.h"

#include <QApplication>
#include <QStandardPaths>

#include <cstdio>

int main(int argc, char** argv)
{
    if (argc != 3) {
        std::fprintf(stderr, "usage: autosave_worker APPLICATION-NAME FILE\n");
        return 2;
    }
    qputenv("QT_QPA_PLATFORM", "offscreen");
    QApplication app(argc, argv);
    QCoreApplication::setApplicationName(QString::fromLocal8Bit(argv[1]));
    QStandardPaths::setTestModeEnabled(true);
    curves::app::MainWindow window;
    window.autosaver().setIntervalSeconds(0);  // written below, when the test expects it
    if (!window.openFile(QString::fromLocal8Bit(argv[2])))
        return 1;
    const auto id = window.editor().addCurve(curves::engine::CurveKind::Natural, {{1, 2, 0}, {3, 4, 0}, {5, 1, 0}});
    window.editor().renameCurve(id, QStringLiteral("drawn before the kill 🍃"));
    if (!window.autosaver().autosaveNow())
        return 1;
    window.autosaver().waitForWrite();
    std::printf("autosaved\n");
    std::fflush(stdout);
    return QApplication::exec();
}
