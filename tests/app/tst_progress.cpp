// Long work off the GUI thread: no dialog for quick work, a progress dialog with Cancel for slow
// work, Cancel returning at once and leaving everything as it was (opening a large file, an
// export), and a save that cannot be cancelled.

#include "support/gui_support.h"

#include "app/background_work.h"
#include "app/export_dialog.h"
#include "io/project_file.h"

#include <QFile>
#include <QProgressDialog>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

#include <atomic>
#include <chrono>
#include <memory>
#include <thread>

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

using namespace curves;
using namespace std::chrono_literals;

namespace {

bool isProgress(QWidget* w)
{
    return qobject_cast<QProgressDialog*>(w) != nullptr;
}

// Work that runs until the test lets it go.
struct Gate {
    std::shared_ptr<std::atomic<bool>> open = std::make_shared<std::atomic<bool>>(false);
    std::function<int()> work() const
    {
        return [open = open] {
            while (!open->load())
                std::this_thread::sleep_for(1ms);
            return 42;
        };
    }
};

// Large enough to be worth a dialog at a 0 ms delay, small enough for the sanitizer build; an
// export must take long enough (tens of milliseconds) for its dialog to be up before it ends.
QString writeLargeProject(const QTemporaryDir& dir, int points = 5'000)
{
    model::Project p;
    model::CurveData c;
    c.spec.kind = engine::CurveKind::CatmullRom;
    for (int i = 0; i < points; ++i)
        c.spec.points.emplace_back(i * 0.01, (i % 13) * 0.1, 0.0);
    p.curves.push_back(c);
    const QString path = dir.filePath(QStringLiteral("large.curves"));
    return io::saveProject(path, p) ? QString() : path;
}

}  // namespace

class ProgressTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void cleanup() { app::setProgressDelay(app::defaultProgressDelay); }

    void quickWorkShowsNoDialog()
    {
        // shared: on a slow machine (a sanitizer build) the watcher outlives this function and
        // sees a later test's dialog
        const auto sawDialog = std::make_shared<bool>(false);
        test::whenModal(isProgress, [sawDialog](QWidget*) { *sawDialog = true; }, 20);
        QCOMPARE(app::runWithProgress<int>(nullptr, QStringLiteral("quick"), [] { return 7; }), std::optional<int>(7));
        QTest::qWait(100);
        QVERIFY(!*sawDialog);
    }

    void cancelReturnsAtOnceAndDropsTheResult()
    {
        app::setProgressDelay(0ms);
        Gate gate;
        QString label;
        test::whenModal(isProgress, [&label](QWidget* w) {
            auto* dialog = static_cast<QProgressDialog*>(w);
            label = dialog->labelText();
            QVERIFY(dialog->findChild<QPushButton*>());
            dialog->findChild<QPushButton*>()->click();
        });
        QCOMPARE(app::runWithProgress<int>(nullptr, QStringLiteral("Opening big.curves…"), gate.work()), std::nullopt);
        QCOMPARE(label, QStringLiteral("Opening big.curves…"));
        gate.open->store(true);  // the abandoned work ends on its own
    }

    void escapeCancelsToo()
    {
        app::setProgressDelay(0ms);
        Gate gate;
        test::whenModal(isProgress, [](QWidget* w) { QTest::keyClick(w, Qt::Key_Escape); });
        QCOMPARE(app::runWithProgress<int>(nullptr, QStringLiteral("Exporting…"), gate.work()), std::nullopt);
        gate.open->store(true);
    }

    void workThatCannotBeCancelledRunsToItsEnd()
    {
        app::setProgressDelay(0ms);
        Gate gate;
        int buttons = -1;  // visible buttons of the dialog
        test::whenModal(isProgress, [&buttons, open = gate.open](QWidget* w) {
            buttons = 0;
            for (const auto* b : w->findChildren<QPushButton*>())
                buttons += b->isVisible() ? 1 : 0;
            QTest::keyClick(w, Qt::Key_Escape);  // not a Cancel here
            open->store(true);
        });
        QCOMPARE(app::runWithProgress<int>(nullptr, QStringLiteral("Saving…"), gate.work(), app::Cancel::NotOffered), std::optional<int>(42));
        QCOMPARE(buttons, 0);  // no Cancel button shown
    }

    void cancellingAnOpenKeepsTheDrawing()
    {
        QTemporaryDir dir;
        const QString large = writeLargeProject(dir);
        QVERIFY(!large.isEmpty());
        // a file that takes as long to read as the test wants (loading a real one is too quick
        // to race): a named pipe, whose writer comes after the Cancel
        const QByteArray pipe = QFile::encodeName(dir.filePath(QStringLiteral("slow.curves")));
        QCOMPARE(::mkfifo(pipe.constData(), 0600), 0);
        auto w = test::shownWindow();
        QVERIFY(w && test::openExample(*w, QStringLiteral("chapter-cubic.curves")));
        const model::Project before = w->document().project();
        app::setProgressDelay(0ms);
        test::whenModal(isProgress, [](QWidget* d) { d->findChild<QPushButton*>()->click(); });
        QVERIFY(!w->openFile(QFile::decodeName(pipe)));
        // the abandoned read ends (an empty file; its result is dropped)
        int writer = -1;
        for (int attempt = 0; writer < 0 && attempt < 5000; ++attempt) {
            writer = ::open(pipe.constData(), O_WRONLY | O_NONBLOCK);  // fails until the reader waits
            if (writer < 0)
                std::this_thread::sleep_for(1ms);
        }
        QVERIFY(writer >= 0);
        ::close(writer);
        QCOMPARE(w->document().project(), before);
        QVERIFY(w->statusBar()->currentMessage().contains(QStringLiteral("cancelled")));
        // and without Cancel it opens
        QVERIFY(w->openFile(large));
        QCOMPARE(w->document().project().curves.front().spec.points.size(), std::size_t(5'000));
        test::closeWindow(w);
    }

    void cancellingAnExportWritesNothing()
    {
        QTemporaryDir dir;
        const QString large = writeLargeProject(dir, 200'000);
        auto w = test::shownWindow();
        QVERIFY(w && w->openFile(large));
        const QString target = dir.filePath(QStringLiteral("out.svg"));
        app::setProgressDelay(0ms);
        test::whenModal([](QWidget* d) { return qobject_cast<app::ExportDialog*>(d) != nullptr; }, [&target](QWidget* d) {
            auto* dialog = static_cast<app::ExportDialog*>(d);
            dialog->setPath(target);
            // looked for for two minutes: the sanitizer build makes the drawing slowly first
            test::whenModal(isProgress, [](QWidget* p) { p->findChild<QPushButton*>()->click(); }, 12000);
            dialog->accept();
        });
        w->findChild<QAction*>(QStringLiteral("actionExport"))->trigger();
        QVERIFY(!QFile::exists(target));
        QVERIFY(w->statusBar()->currentMessage().contains(QStringLiteral("nothing was written")));
        test::closeWindow(w);
    }
};

QTEST_MAIN(ProgressTest)
#include "tst_progress.moc"
