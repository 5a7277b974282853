#pragma once
// The headless command line: --sample, --export (svg, pdf, png, dxf), --help, --version. Needs
// no display: text formats run on a QCoreApplication, PDF and PNG on the offscreen platform.

#include <QStringList>

class QIODevice;

namespace curves::app {

enum ExitCode : int {
    Success = 0,
    InvalidInput = 2,  // bad file, bad option, unwritable output: one message on stderr, nothing on stdout
};

// True if `arguments` ask for a headless action (so main() need not start the window).
[[nodiscard]] bool isHeadless(const QStringList& arguments);
// True if that action paints (PDF, PNG export): it needs a QGuiApplication, offscreen is enough.
[[nodiscard]] bool needsGuiApplication(const QStringList& arguments);

// Runs a headless action; arguments[0] is the program name. Output goes to `out` (stdout),
// messages to `err` (stderr), and with `showProgress` (stderr is a terminal) a line per stage of
// reading, solving and writing, with its time.
[[nodiscard]] int runCli(const QStringList& arguments, QIODevice& out, QIODevice& err, bool showProgress = false);

}  // namespace curves::app
