#include "app/background_work.h"

#include <QCoreApplication>
#include <QElapsedTimer>
#include <QGuiApplication>
#include <QEventLoop>
#include <QProgressDialog>
#include <QThread>
#include <QThreadPool>
#include <QTimer>

#include <atomic>

namespace curves::app {

namespace {
std::chrono::milliseconds progressDelay = defaultProgressDelay;
}  // namespace

void setProgressDelay(std::chrono::milliseconds delay)
{
    progressDelay = delay;
}

bool runWithProgress(QWidget* parent, const QString& label, std::function<void()> work, Cancel cancel)
{
    auto done = std::make_shared<std::atomic<bool>>(false);
    QThreadPool::globalInstance()->start([done, work = std::move(work)] {
        work();
        done->store(true);
    });
    // first the short wait nobody notices: no dialog, and no input reaches the window meanwhile
    QElapsedTimer clock;
    clock.start();
    while (!done->load() && clock.elapsed() < progressDelay.count()) {
        QCoreApplication::processEvents(QEventLoop::ExcludeUserInputEvents, 5);
        QThread::msleep(2);
    }
    if (done->load())
        return true;
    // then a modal dialog; the GUI thread polls, so nothing ever calls back into a gone dialog
    // no text, no Cancel button
    const QString cancelText = cancel == Cancel::Offered ? QCoreApplication::translate("BackgroundWork", "Cancel") : QString();
    QProgressDialog dialog(label, cancelText, 0, 0, parent);
    dialog.setObjectName(QStringLiteral("progressDialog"));
    dialog.setWindowTitle(QGuiApplication::applicationDisplayName());
    dialog.setWindowModality(parent ? Qt::WindowModal : Qt::ApplicationModal);
    dialog.setMinimumDuration(0);
    QEventLoop loop;
    QTimer poll;
    QObject::connect(&poll, &QTimer::timeout, &loop, [&] {
        if (done->load() || dialog.wasCanceled())  // cancel() sets the flag without a signal
            loop.quit();
    });
    QObject::connect(&dialog, &QProgressDialog::canceled, &loop, &QEventLoop::quit);
    if (cancel == Cancel::Offered)  // Esc closes the dialog: that is a Cancel too
        QObject::connect(&dialog, &QDialog::rejected, &dialog, &QProgressDialog::cancel);
    poll.start(10);
    dialog.show();
    loop.exec();
    return done->load() && !dialog.wasCanceled();
}

}  // namespace curves::app
