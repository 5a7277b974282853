// A save cannot be torn by a kill: a real process saving a large project is SIGKILLed at random
// moments, at least 30 times; the file on disk is always exactly the old version or the new one
// (byte for byte, so loadable), never empty or a mixture, and no temporary file is left behind.
// The same for autosave's recovery entry.

#include "kill_test_project.h"

#include "io/project_file.h"
#include "io/project_writer.h"
#include "io/recovery_store.h"

#include <QDir>
#include <QElapsedTimer>
#include <QFile>
#include <QFileInfo>
#include <QProcess>
#include <QTemporaryDir>
#include <QTest>
#include <QThread>

#include <algorithm>
#include <random>

using namespace curves;

namespace {

#if defined(__SANITIZE_ADDRESS__)
constexpr int projectPoints = 100'000;  // the sanitizer build is ten times slower
#else
constexpr int projectPoints = 1'000'000;
#endif
constexpr int kills = 30;
constexpr int recoveryPoints = projectPoints / 10;  // the same code path, a tenth of the time

QByteArray contents(const QString& path)
{
    QFile f(path);
    return f.open(QIODevice::ReadOnly) ? f.readAll() : QByteArray();
}

}  // namespace

class TestSaveKill : public QObject {
    Q_OBJECT
private slots:
    void aKilledSaveLeavesTheOldOrTheNewFile_data()
    {
        QTest::addColumn<bool>("recovery");
        QTest::newRow("project file") << false;
        QTest::newRow("recovery entry") << true;
    }

    void aKilledSaveLeavesTheOldOrTheNewFile()
    {
        QFETCH(bool, recovery);
        const int points = recovery ? recoveryPoints : projectPoints;
        const QByteArray versionA = io::writeProject(test::killTestProject(points, 'A'));
        const QByteArray versionB = io::writeProject(test::killTestProject(points, 'B'));
        QVERIFY(versionA.size() > 1000 && versionA != versionB);
        QTemporaryDir dir;
        // the recovery entry's folder is made by the first worker
        const QString target = recovery ? dir.path() : dir.filePath(QStringLiteral("big.curves"));
        QString path = target;
        auto arguments = [&](const char* first) {
            QStringList a{target, QString::number(points), QLatin1String(first)};
            if (recovery)
                a << QStringLiteral("recovery");
            return a;
        };
        auto leftOver = [&] {  // what is in the folder besides the file itself
            QStringList files = QDir(QFileInfo(path).absolutePath()).entryList(QDir::Files | QDir::Hidden);
            files.removeAll(QFileInfo(path).fileName());
            files.removeAll(QStringLiteral("info.json"));  // a recovery entry's other files
            files.removeAll(QStringLiteral("lock"));
            // QLockFile's own guard while it removes a dead worker's stale lock: a kill inside that
            // moment leaves it, and the next QLockFile clears it the same way (seen under ASan)
            files.removeAll(QStringLiteral("lock.rmlock"));
            return files;
        };

        // how long one save takes here, to spread the kills over it
        QProcess worker;
        worker.setProgram(QStringLiteral(SAVE_WORKER));
        worker.setArguments(arguments("A"));
        worker.start();
        QVERIFY(worker.waitForReadyRead(60'000) && worker.readLine() == "ready\n");
        QElapsedTimer clock;
        clock.start();
        while (!worker.canReadLine())
            QVERIFY(worker.waitForReadyRead(60'000));
        const qint64 saveMs = std::max<qint64>(clock.elapsed(), 1);
        QCOMPARE(worker.readLine(), QByteArray("saved A\n"));
        worker.kill();
        worker.waitForFinished();
        if (recovery) {
            const auto entries = io::recoverableEntries(target);
            QCOMPARE(entries.size(), std::size_t(1));
            path = entries.front().documentFile;
        }
        QCOMPARE(contents(path), versionA);

        // The kills spread over [0, window] ms after the worker is ready; on a loaded machine a
        // save takes longer than the one measured, so the window adapts: it grows after a kill that
        // came before the save finished and shrinks after one that came later, keeping both kinds
        // frequent. At least `kills` kills, and more (up to three times as many) until both kinds
        // have happened.
        std::mt19937 rng(20261217);
        double window = double(saveMs) * 1.5;
        int sawA = 0, sawB = 0, early = 0, late = 0, k = 0;
        for (; k < kills || ((early == 0 || late == 0) && k < 3 * kills); ++k) {
            const QByteArray before = contents(path);
            worker.setArguments(arguments(before == versionA ? "B" : "A"));
            worker.start();
            QVERIFY(worker.waitForReadyRead(60'000));
            QThread::msleep(static_cast<unsigned long>(std::uniform_real_distribution<double>(0.0, window)(rng)));
            worker.kill();
            QVERIFY(worker.waitForFinished(60'000));
            const QByteArray after = contents(path);
            QVERIFY2(after == versionA || after == versionB,
                     qPrintable(QStringLiteral("kill %1: the file is %2 bytes and neither version").arg(k).arg(after.size())));
            (after == versionA ? sawA : sawB)++;
            if (after == before) {  // killed before the save ended
                ++early;
                window *= 1.5;
            } else {
                ++late;
                window = std::max(1.0, window * 0.8);
            }
            const QStringList left = leftOver();  // no temporary file
            QVERIFY2(left.isEmpty(), qPrintable(QStringLiteral("kill %1 left %2").arg(k).arg(left.join(QStringLiteral(", ")))));
        }
        qInfo("%s of %d points: %lld ms; after %d kills the file was version A %d times, B %d times "
              "(%d kills before a save ended, %d after)",
              recovery ? "recovery write" : "save", points, saveMs, k, sawA, sawB, early, late);
        // both kinds happened: kills landed during saves and after them
        QVERIFY(early > 0 && late > 0);
        QVERIFY(std::holds_alternative<io::LoadedProject>(io::loadProject(path)));
    }
};

QTEST_GUILESS_MAIN(TestSaveKill)
#include "tst_save_kill.moc"
