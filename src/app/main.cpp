// curvedesigner: the designer window, or a headless command (--sample, --export, --help, --version).

#include "app/cli.h"
#include "app/huge_page_heap.h"
#include "app/main_window.h"

#include <QApplication>
#include <QGuiApplication>
#include <QFile>
#include <QFileInfo>
#include <QIcon>
#include <QTimer>

#include <csignal>
#include <unistd.h>

namespace {

// Headless runs own their stderr: one message for the user, not Qt's notes about the platform.
void quietMessages(QtMsgType type, const QMessageLogContext&, const QString& message)
{
    if (type == QtCriticalMsg || type == QtFatalMsg)
        fprintf(stderr, "curvedesigner: %s\n", qPrintable(message));
}

}  // namespace

int main(int argc, char* argv[])
{
    curves::app::startWithHugePageHeap(argv);  // may start the program again, once
    // A write past the file-size limit (ulimit -f) would kill the process with SIGXFSZ, losing
    // the unsaved drawing; ignored, the write fails and is reported like a full disk.
    std::signal(SIGXFSZ, SIG_IGN);
    QCoreApplication::setApplicationName(QStringLiteral("curvedesigner"));
    QCoreApplication::setApplicationVersion(QStringLiteral(CURVES_VERSION));
    QCoreApplication::setOrganizationName(QStringLiteral("Curve Designer"));
    QStringList arguments;
    for (int i = 0; i < argc; ++i)
        arguments << QString::fromLocal8Bit(argv[i]);
    if (curves::app::isHeadless(arguments)) {
        qInstallMessageHandler(quietMessages);
        auto run = [&] {
            QFile out, err;
            if (!out.open(stdout, QIODevice::WriteOnly) || !err.open(stderr, QIODevice::WriteOnly))
                return int(curves::app::InvalidInput);
            return curves::app::runCli(arguments, out, err, ::isatty(STDERR_FILENO) == 1);
        };
        if (curves::app::needsGuiApplication(arguments)) {  // painting, but never a window
            if (qEnvironmentVariableIsEmpty("QT_QPA_PLATFORM"))
                qputenv("QT_QPA_PLATFORM", "offscreen");
            QGuiApplication app(argc, argv);
            return run();
        }
        QCoreApplication app(argc, argv);  // no display needed
        return run();
    }
    QApplication app(argc, argv);
    QApplication::setApplicationDisplayName(QStringLiteral("Curve Designer"));
    QGuiApplication::setDesktopFileName(QStringLiteral("org.curvedesigner.CurveDesigner"));
    curves::app::MainWindow window;
    QApplication::setWindowIcon(QIcon(QStringLiteral(":/icons/curvedesigner.svg")));
    window.show();
    const QStringList files = arguments.mid(1);
    if (!files.isEmpty() && !files.front().startsWith(QLatin1Char('-')))
        window.openFile(files.front());
    // after a crash: the autosaved drawings, once the window is up
    QTimer::singleShot(0, &window, [&window] { window.offerRecovery(); });
    return QApplication::exec();
}
