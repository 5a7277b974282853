// The program's start with a huge-page heap (app/huge_page_heap.h): when it restarts itself, and
// that a restarted program (a probe that starts as the program does) runs once more, with the
// variables removed again, and not when the user set glibc tunables of their own.

#include "app/huge_page_heap.h"

#include <QFile>
#include <QProcess>
#include <QTest>

using curves::app::shouldRestartForHugePages;

namespace {

QString kernelSetting()
{
    QFile f(QStringLiteral("/sys/kernel/mm/transparent_hugepage/enabled"));
    return f.open(QIODevice::ReadOnly) ? QString::fromLatin1(f.readLine()).trimmed() : QString();
}

QString probe(const QProcessEnvironment& environment)
{
    QProcess p;
    p.setProcessEnvironment(environment);
    p.start(QStringLiteral(HUGE_PAGE_PROBE), {});
    if (!p.waitForFinished(30000) || p.exitCode() != 0)
        return QStringLiteral("the probe failed");
    return QString::fromLatin1(p.readAllStandardOutput()).trimmed();
}

QProcessEnvironment cleanEnvironment()
{
    QProcessEnvironment e = QProcessEnvironment::systemEnvironment();
    e.remove(QStringLiteral("GLIBC_TUNABLES"));
    e.remove(QStringLiteral("CURVEDESIGNER_HUGE_PAGE_HEAP"));
    return e;
}

}  // namespace

class HugePageHeap final : public QObject {
    Q_OBJECT
private slots:
    void decidesFromTheEnvironmentAndTheKernel()
    {
        QVERIFY(shouldRestartForHugePages(nullptr, nullptr, "always [madvise] never"));
        QVERIFY(shouldRestartForHugePages("", nullptr, "always [madvise] never"));
        QVERIFY(!shouldRestartForHugePages(nullptr, "1", "always [madvise] never"));  // restarted already
        QVERIFY(!shouldRestartForHugePages("glibc.malloc.arena_max=2", nullptr, "always [madvise] never"));  // the user's own
        QVERIFY(!shouldRestartForHugePages(nullptr, nullptr, "[always] madvise never"));  // huge pages anyway
        QVERIFY(!shouldRestartForHugePages(nullptr, nullptr, "always madvise [never]"));
        QVERIFY(!shouldRestartForHugePages(nullptr, nullptr, ""));  // no such file: an older or other kernel
    }

    void aRestartedProgramRunsOnceWithTheVariablesRemoved()
    {
        const bool restarts = kernelSetting().contains(QLatin1String("[madvise]"));
        const QString out = probe(cleanEnvironment());
        qInfo("kernel: %s; probe: %s", qPrintable(kernelSetting()), qPrintable(out));
        QVERIFY2(out.startsWith(restarts ? QLatin1String("restarted=1") : QLatin1String("restarted=0")), qPrintable(out));
        QVERIFY2(out.contains(QLatin1String("tunables=unset marker=unset")), qPrintable(out));
    }

    void theUsersTunablesAreLeftAlone()
    {
        QProcessEnvironment e = cleanEnvironment();
        e.insert(QStringLiteral("GLIBC_TUNABLES"), QStringLiteral("glibc.malloc.arena_max=2"));
        const QString out = probe(e);
        QVERIFY2(out.startsWith(QLatin1String("restarted=0 tunables=set marker=unset")), qPrintable(out));
    }
};

QTEST_GUILESS_MAIN(HugePageHeap)
#include "tst_huge_page_heap.moc"
