// Autosave and recovery through the window: recovery copies written while there are unsaved
// changes and removed on save or close, a real SIGKILL followed by a recovery, the two-instance
// rule, the recovery dialog's Recover / Discard / Later, Revert to Saved, .bak backups, and a
// save to a full disk that keeps the old file and the changes.

#include "support/file_size_limit.h"
#include "support/gui_support.h"

#include "app/autosaver.h"
#include "app/recovery_dialog.h"
#include "io/project_file.h"
#include "io/project_writer.h"
#include "io/recovery_store.h"

#include <QDir>
#include <QFile>
#include <QProcess>
#include <QSettings>
#include <QSpinBox>
#include <QStandardPaths>
#include <QTemporaryDir>
#include <QTest>
#include <QTreeWidget>

using namespace curves;
using curves::test::action;

namespace {

QByteArray contents(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

// A small project file to open and edit.
QString writeSample(const QTemporaryDir& dir, const QString& name = QStringLiteral("sample.curves"))
{
    model::Project p;
    p.title = QStringLiteral("sample");
    model::CurveData c;
    c.name = QStringLiteral("first");
    c.spec.kind = engine::CurveKind::CatmullRom;
    c.spec.points = {{0, 0, 0}, {10, 5, 0}, {20, 0, 0}};
    p.curves.push_back(c);
    const QString path = dir.filePath(name);
    return io::saveProject(path, p) ? QString() : path;
}

bool storeIsEmpty()
{
    return QDir(io::defaultRecoveryStore()).entryList(QDir::AllEntries | QDir::NoDotAndDotDot).isEmpty();
}

// A worker process (autosave_worker) that autosaved an edit of `file` and is still running.
struct Worker {
    QProcess process;
    bool start(const QString& file)
    {
        process.setProgram(QStringLiteral(AUTOSAVE_WORKER));
        process.setArguments({QCoreApplication::applicationName(), file});
        process.setProcessChannelMode(QProcess::ForwardedErrorChannel);
        process.start();
        return process.waitForReadyRead(30'000) && process.readLine() == "autosaved\n";
    }
    void kill()  // SIGKILL: no destructor, no cleanup, as a crash
    {
        process.kill();
        process.waitForFinished();
    }
};

// A sample file, edited and autosaved by a worker that was then killed: what a crash leaves.
QString crashedEdit(const QTemporaryDir& dir)
{
    const QString path = writeSample(dir);
    Worker worker;
    if (!worker.start(path))
        return {};
    worker.kill();
    return path;
}

}  // namespace

class AutosaveTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }
    void init()
    {
        QSettings().clear();
        QDir(io::defaultRecoveryStore()).removeRecursively();
    }

    void anAutosaveWritesTheDocumentAndASaveRemovesIt()
    {
        QTemporaryDir dir;
        const QString path = writeSample(dir);
        auto w = test::shownWindow();
        QVERIFY(w && w->openFile(path));
        QVERIFY(!w->autosaver().autosaveNow());  // nothing to recover yet
        const auto id = w->document().project().curves[0].id;
        QVERIFY(w->editor().movePoints(id, {1}, {{12, 7, 0}}));
        QVERIFY(w->autosaver().autosaveNow());
        w->autosaver().waitForWrite();
        const QString recovery = w->autosaver().recoveryFile();
        QVERIFY(recovery.startsWith(io::defaultRecoveryStore()));
        auto loaded = io::loadProject(recovery);
        QVERIFY(std::holds_alternative<io::LoadedProject>(loaded));
        QCOMPARE(io::writeProject(std::get<io::LoadedProject>(loaded).project), io::writeProject(w->document().project()));
        QVERIFY(!w->autosaver().autosaveNow());  // no change since

        QVERIFY(w->saveTo(path));  // the file holds it now: no recovery copy
        QVERIFY(!QFile::exists(recovery));
        QVERIFY(storeIsEmpty());
        test::closeWindow(w);
    }

    void theTimerAutosavesAndUndoingToTheSavedStateRemovesTheCopy()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        w->autosaver().setIntervalSeconds(1);
        w->editor().addCurve(engine::CurveKind::Natural, {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}});
        QTRY_VERIFY_WITH_TIMEOUT(!w->autosaver().recoveryFile().isEmpty() && QFile::exists(w->autosaver().recoveryFile()), 5000);
        const QString recovery = w->autosaver().recoveryFile();
        w->document().undoStack().undo();  // back to the (empty, clean) start
        QVERIFY(w->document().undoStack().isClean());
        QVERIFY(!QFile::exists(recovery));
        test::closeWindow(w);
    }

    void theIntervalIsAPreference()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        QCOMPARE(w->autosaver().intervalSeconds(), app::defaultAutosaveSeconds);
        QTimer::singleShot(0, [] {
            QWidget* dialog = QApplication::activeModalWidget();
            QVERIFY(dialog);
            auto* seconds = dialog->findChild<QSpinBox*>(QStringLiteral("autosaveSeconds"));
            QVERIFY(seconds);
            seconds->setValue(0);
            QTest::keyClick(dialog, Qt::Key_Return);
        });
        action(*w, "actionPreferences")->trigger();
        QCOMPARE(w->autosaver().intervalSeconds(), 0);
        QCOMPARE(app::autosaveSecondsSetting(), 0);
        test::closeWindow(w);
    }

    void afterAKillTheNextStartRecoversTheEdits()
    {
        QTemporaryDir dir;
        const QString path = writeSample(dir);
        const QByteArray onDisk = contents(path);
        Worker worker;
        QVERIFY(worker.start(path));
        // a running instance's entry is its own: neither listed nor taken
        QVERIFY(io::recoverableEntries(io::defaultRecoveryStore()).empty());
        worker.kill();

        const auto entries = io::recoverableEntries(io::defaultRecoveryStore());
        QCOMPARE(entries.size(), std::size_t(1));
        QCOMPARE(entries[0].info.originalPath, path);
        QCOMPARE(entries[0].displayName(), QStringLiteral("sample.curves"));
        QVERIFY(entries[0].bytes > 0);

        auto w = test::shownWindow();
        QVERIFY(w);
        QTimer::singleShot(0, [] {
            auto* dialog = qobject_cast<app::RecoveryDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog);
            auto* list = dialog->findChild<QTreeWidget*>(QStringLiteral("entries"));
            QCOMPARE(list->topLevelItemCount(), 1);
            QCOMPARE(list->topLevelItem(0)->text(0), QStringLiteral("sample.curves"));
            QCOMPARE(list->topLevelItem(0)->text(2), QStringLiteral("just now"));
            dialog->findChild<QAbstractButton*>(QStringLiteral("recoverButton"))->click();
        });
        w->offerRecovery();
        // the edit is back, unsaved, with the original path: Save writes where the user expects
        QCOMPARE(w->filePath(), path);
        QVERIFY(!w->document().undoStack().isClean());
        QVERIFY(w->windowTitle().contains(QLatin1Char('*')) || w->isWindowModified());
        QCOMPARE(w->document().project().curves.size(), std::size_t(2));
        QCOMPARE(w->document().project().curves[1].name, QStringLiteral("drawn before the kill 🍃"));
        QCOMPARE(contents(path), onDisk);
        // still recoverable until saved, and held by this window now
        QVERIFY(QFile::exists(w->autosaver().recoveryFile()));
        QVERIFY(io::recoverableEntries(io::defaultRecoveryStore()).empty());
        QVERIFY(w->saveTo(path));
        QVERIFY(storeIsEmpty());
        auto reloaded = io::loadProject(path);
        QCOMPARE(std::get<io::LoadedProject>(reloaded).project.curves.size(), std::size_t(2));
        test::closeWindow(w);
    }

    void laterKeepsTheCopiesAndDiscardDeletesThem()
    {
        QTemporaryDir dir;
        QVERIFY(!crashedEdit(dir).isEmpty());
        auto w = test::shownWindow();
        QVERIFY(w);
        test::clickInNextModal(QStringLiteral("laterButton"));
        w->offerRecovery();
        QCOMPARE(io::recoverableEntries(io::defaultRecoveryStore()).size(), std::size_t(1));
        QVERIFY(w->document().project().curves.empty());

        // File > Recover Autosaved Drawings: Discard, confirmed
        QTimer::singleShot(0, [] {
            QWidget* dialog = QApplication::activeModalWidget();
            QVERIFY(dialog);
            test::answerNextMessageBox(QMessageBox::Discard);
            dialog->findChild<QAbstractButton*>(QStringLiteral("discardButton"))->click();
        });
        action(*w, "actionRecover")->trigger();
        QVERIFY(io::recoverableEntries(io::defaultRecoveryStore()).empty());
        QVERIFY(storeIsEmpty());
        test::closeWindow(w);
    }

    void aRecoveredDrawingOpensInANewWindowWhenThisOneIsInUse()
    {
        QTemporaryDir dir;
        const QString path = crashedEdit(dir);
        QVERIFY(!path.isEmpty());
        auto w = test::shownWindow();
        QVERIFY(w && w->openFile(path));
        test::clickInNextModal(QStringLiteral("recoverButton"));
        w->offerRecovery();
        QCOMPARE(w->document().project().curves.size(), std::size_t(1));  // this one untouched
        app::MainWindow* other = nullptr;
        for (QWidget* top : QApplication::topLevelWidgets())
            if (auto* m = qobject_cast<app::MainWindow*>(top); m && m != w.get() && m->isVisible())
                other = m;
        QVERIFY(other);
        QCOMPARE(other->filePath(), path);
        QCOMPARE(other->document().project().curves.size(), std::size_t(2));
        other->document().undoStack().setClean();  // closing it without the prompt ends its entry
        other->close();
        QTRY_VERIFY(storeIsEmpty());
        test::closeWindow(w);
    }

    void revertToSavedReloadsTheFile()
    {
        QTemporaryDir dir;
        const QString path = writeSample(dir);
        auto w = test::shownWindow();
        QVERIFY(w && w->openFile(path));
        QVERIFY(!action(*w, "actionRevert")->isEnabled());  // nothing to revert
        const auto id = w->document().project().curves[0].id;
        QVERIFY(w->editor().movePoints(id, {0}, {{-5, -5, 0}}));
        QVERIFY(action(*w, "actionRevert")->isEnabled());
        test::answerNextMessageBox(QMessageBox::Cancel);
        action(*w, "actionRevert")->trigger();
        QCOMPARE(w->document().project().curves[0].spec.points[0], engine::Vec3(-5, -5, 0));
        test::clickInNextModal(QStringLiteral("revertButton"));
        action(*w, "actionRevert")->trigger();
        QCOMPARE(w->document().project().curves[0].spec.points[0], engine::Vec3(0, 0, 0));
        QVERIFY(w->document().undoStack().isClean());
        QVERIFY(!action(*w, "actionRevert")->isEnabled());
        test::closeWindow(w);
    }

    void aBackupKeepsThePreviousVersion()
    {
        QTemporaryDir dir;
        const QString path = writeSample(dir);
        const QByteArray first = contents(path);
        auto w = test::shownWindow();
        QVERIFY(w && w->openFile(path));
        const auto id = w->document().project().curves[0].id;
        QVERIFY(w->editor().movePoints(id, {0}, {{1, 1, 0}}));
        QVERIFY(w->saveTo(path));
        QVERIFY(!QFile::exists(path + QStringLiteral(".bak")));  // off by default
        QSettings().setValue(QStringLiteral("files/backup"), true);
        const QByteArray second = contents(path);
        QVERIFY(w->editor().movePoints(id, {0}, {{2, 2, 0}}));
        QVERIFY(w->saveTo(path));
        QCOMPARE(contents(path + QStringLiteral(".bak")), second);
        QVERIFY(contents(path) != second && second != first);
        test::closeWindow(w);
    }

    void aSaveToAFullDiskKeepsTheFileAndTheChanges()
    {
        QTemporaryDir dir;
        const QString path = writeSample(dir);
        const QByteArray before = contents(path);
        auto w = test::shownWindow();
        QVERIFY(w && w->openFile(path));
        std::vector<engine::Vec3> many;
        for (int i = 0; i < 2000; ++i)
            many.emplace_back(i, i % 7, 0);
        w->editor().addCurve(engine::CurveKind::CatmullRom, many);
        QString message;
        test::answerNextMessageBox(QMessageBox::Ok, &message);
        bool saved = true;
        {
            const test::FileSizeLimit fullDisk(4096);  // writes beyond 4 KiB fail
            QVERIFY(fullDisk.isActive());
            saved = w->saveTo(path);
        }
        QVERIFY(!saved);
        QVERIFY2(message.contains(QStringLiteral("cannot be written")) && message.contains(QStringLiteral("Free some space")), qPrintable(message));
        QCOMPARE(contents(path), before);
        QVERIFY(!w->document().undoStack().isClean());
        QCOMPARE(w->document().project().curves.size(), std::size_t(2));
        test::closeWindow(w);
    }
};

QTEST_MAIN(AutosaveTest)
#include "tst_autosave.moc"
