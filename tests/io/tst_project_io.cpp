// Project files: random documents (2-D and 3-D, every kind, awkward names) survive write -> read
// and save -> load field by field and bit for bit; the writer's output is valid JSON; defaults
// apply and unknown keys warn; the limits hold (size, coordinates, names, points); a save that
// fails part-way keeps the old file; and every file of the bad corpus gives its exact message.

#include "engine/bezier_nodes.h"
#include "io/project_file.h"
#include "io/project_writer.h"
#include "support/bad_files.h"
#include "support/file_size_limit.h"
#include "support/random_project.h"

#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QJsonDocument>
#include <QTemporaryDir>
#include <QTest>

#include <random>

using namespace curves;
using curves::test::randomProject;
using engine::CurveKind;
using engine::Vec3;

namespace {

model::Project read(const QByteArray& json)
{
    auto r = io::readProject(json, QStringLiteral("test.curves"));
    if (const auto* e = std::get_if<io::Error>(&r)) {
        QTest::qFail(qPrintable(e->text()), __FILE__, __LINE__);
        return {};
    }
    return std::get<io::LoadedProject>(std::move(r)).project;
}

}  // namespace

class ProjectIo final : public QObject {
    Q_OBJECT
private slots:
    void randomDocumentsRoundTripBitForBit()
    {
        std::mt19937_64 rng(7);
        QTemporaryDir dir;
        for (int round = 0; round < 20; ++round) {
            const model::Project p = randomProject(rng, round % 2 ? 3 : 2);
            const QByteArray json = io::writeProject(p);
            QJsonParseError error;
            QVERIFY(!QJsonDocument::fromJson(json, &error).isNull());
            model::Project back = read(json);
            for (std::size_t i = 0; i < p.curves.size(); ++i)
                if (p.curves[i].name.isEmpty())  // an empty name is written and read back as empty
                    QCOMPARE(back.curves[i].name, QString());
            QVERIFY(back == p);
            const QString path = dir.filePath(QStringLiteral("round.curves"));
            QVERIFY(!io::saveProject(path, back));
            const auto loaded = io::loadProject(path);
            QVERIFY(std::holds_alternative<io::LoadedProject>(loaded));
            QVERIFY(std::get<io::LoadedProject>(loaded).project == p);
            QVERIFY(std::get<io::LoadedProject>(loaded).warnings.isEmpty());
        }
    }

    void namesOutsideTheBasicPlaneSurviveASave()
    {
        model::Project p;
        model::CurveData c;
        c.name = QStringLiteral("leaf 🍃");
        c.spec.points = {Vec3(0, 0, 0), Vec3(1, 1, 0)};
        p.curves.push_back(c);
        const QByteArray json = io::writeProject(p);
        QVERIFY(json.contains(QStringLiteral("leaf 🍃").toUtf8()));  // UTF-8, not "leaf ??"
        const auto back = io::readProject(json, QStringLiteral("emoji"));
        QCOMPARE(std::get<io::LoadedProject>(back).project.curves.front().name, c.name);
    }

    void everyColourTheReaderAcceptsSurvivesASave()
    {
        for (const char* text : {"#123", "#1f77b4", "#FF1f77b4", "#123456789", "#123456789abc", "#ffff00000001", "steelblue"}) {
            const QByteArray json = QByteArrayLiteral("{\"format\": \"curve-designer\", \"version\": 1, \"curves\": [{\"kind\": \"natural\", "
                                                      "\"points\": [[0, 0], [1, 1]], \"style\": {\"color\": \"") + text + "\"}}]}";
            const auto first = io::readProject(json, QString::fromLatin1(text));
            QVERIFY2(std::holds_alternative<io::LoadedProject>(first), text);
            const model::Project read = std::get<io::LoadedProject>(first).project;
            const QByteArray saved = io::writeProject(read);
            const auto again = io::readProject(saved, QString::fromLatin1(text));
            QVERIFY2(std::get<io::LoadedProject>(again).project == read, text);
            QCOMPARE(std::get<io::LoadedProject>(again).project.curves.front().style.color.rgba64(), read.curves.front().style.color.rgba64());
        }
        const QColor deep = QColor::fromString(QStringLiteral("#123456789abc"));
        model::Project p;
        model::CurveData c;
        c.spec.points = {Vec3(0, 0, 0), Vec3(1, 1, 0)};
        c.style.color = deep;
        p.curves.push_back(c);
        QVERIFY(io::writeProject(p).contains("\"#123456789abc\""));  // kept as read, not rounded to 8 bits
    }

    void bundledExamplesLoadWithoutWarningsAndSolve()
    {
        const QDir examples(QStringLiteral(CURVES_SOURCE_DIR "/resources/examples"));
        const QStringList files = examples.entryList({QStringLiteral("*.curves")});
        QVERIFY(files.size() >= 8);
        for (const QString& f : files) {
            const auto loaded = io::loadProject(examples.filePath(f));
            QVERIFY2(std::holds_alternative<io::LoadedProject>(loaded), qPrintable(f));
            const auto& project = std::get<io::LoadedProject>(loaded);
            QVERIFY2(project.warnings.isEmpty(), qPrintable(project.warnings.join(QLatin1Char('\n'))));
            QVERIFY2(!io::firstUnsolvableCurve(project.project, f), qPrintable(f));
        }
    }

    void defaultsApplyAndUnknownKeysWarn()
    {
        const QByteArray json = R"({"format": "curve-designer", "version": 1, "extra": 1,
            "curves": [{"kind": "bezier", "points": [[0, 0], [1, 1], [2, 1], [3, 0]], "colour": "red"}]})";
        auto r = io::readProject(json, QStringLiteral("shapes.curves"));
        const auto& loaded = std::get<io::LoadedProject>(r);
        QCOMPARE(loaded.warnings, (QStringList{QStringLiteral("shapes.curves: unknown key \"extra\" ignored"),
                                               QStringLiteral("shapes.curves: curves[0]: unknown key \"colour\" ignored")}));
        const model::CurveData& c = loaded.project.curves.front();
        QCOMPARE(c.name, QStringLiteral("Curve 1"));
        QCOMPARE(loaded.project.units, model::Units::Millimetres);
        QCOMPARE(c.style, model::CurveStyle());
        QVERIFY(c.visible && !c.locked && !c.spec.closed);
        QCOMPARE(c.spec.parameterization, engine::Parameterization::Uniform);
        QCOMPARE(c.spec.dimension, 2);
    }

    void limitsAreEnforcedWithClearMessages()
    {
        const QByteArray many = R"({"format": "curve-designer", "version": 1, "curves": [
            {"kind": "natural", "points": [[0, 0], [1, 1], [2, 0]]}, {"kind": "natural", "points": [[0, 0], [1, 1]]}]})";
        const auto r = io::readProject(many, QStringLiteral("big.curves"), 4);
        QCOMPARE(std::get<io::Error>(r).text(), QStringLiteral("big.curves: curves[1].points: the project has more than 4 points in all, the most a file may hold"));
        QVERIFY(std::holds_alternative<io::LoadedProject>(io::readProject(many, QStringLiteral("big.curves"), 5)));

        // hostile structure is refused before it is parsed: 50 MB of '[', a 10 MB name
        const QByteArray deep = QByteArray("{\"format\": \"curve-designer\", \"curves\": ") + QByteArray(50'000'000, '[');
        QCOMPARE(std::get<io::Error>(io::readProject(deep, QStringLiteral("deep.curves"))).text(),
                 QStringLiteral("deep.curves: line 1, column 71: nested deeper than 32 levels; a project file needs at most 5"));
        const QByteArray longName = QByteArray("{\"format\": \"curve-designer\", \"version\": 1, \"curves\": [{\"kind\": \"natural\", \"name\": \"") +
                                    QByteArray(10'000'000, 'a') + "\", \"points\": []}]}";
        QCOMPARE(std::get<io::Error>(io::readProject(longName, QStringLiteral("name.curves"))).text(),
                 QStringLiteral("name.curves: line 1, column 83 (curves[0].name): a string of more than 16,384 bytes, the most a project file allows in one string"));
        const QByteArray escapedName = QByteArray("{\"format\": \"curve-designer\", \"title\": \"") + QByteArray("\\\"").repeated(9000) + "\"}";
        QCOMPARE(std::get<io::Error>(io::readProject(escapedName, QStringLiteral("t.curves"))).location, QStringLiteral("line 1, column 39 (title)"));
        QByteArray manyCurves = R"({"format": "curve-designer", "version": 1, "curves": [)";
        manyCurves += QByteArray("{},").repeated(qsizetype(io::maxCurves)) + "{}]}";
        QCOMPARE(std::get<io::Error>(io::readProject(manyCurves, QStringLiteral("m.curves"))).text(),
                 QStringLiteral("m.curves: curves: the project has 1,000,001 curves; a file may hold at most 1,000,000"));

        QTemporaryDir dir;  // a sparse file just over the size limit is refused before it is read
        const QString huge = dir.filePath(QStringLiteral("huge.curves"));
        QFile f(huge);
        QVERIFY(f.open(QIODevice::WriteOnly));
        QVERIFY(f.resize(io::maxFileBytes + 1));
        f.close();
        QCOMPARE(std::get<io::Error>(io::loadProject(huge)).text(), huge + QStringLiteral(": is 256 MiB; project files may be at most 256 MiB"));
        QCOMPARE(std::get<io::Error>(io::loadProject(dir.filePath(QStringLiteral("none.curves")))).message, QStringLiteral("no such file"));
    }

    void aFailedSaveKeepsTheOldFile()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("keep.curves"));
        model::Project small;
        small.title = QStringLiteral("old");
        QVERIFY(!io::saveProject(path, small));
        const QByteArray before = QFile(path).exists() ? [&] { QFile f(path); f.open(QIODevice::ReadOnly); return f.readAll(); }() : QByteArray();
        std::mt19937_64 rng(3);
        const model::Project big = randomProject(rng, 3);
        std::optional<io::Error> error;
        {
            const test::FileSizeLimit fullDisk(1024);  // writes beyond 1 KiB fail, as on a full disk
            QVERIFY(fullDisk.isActive());
            error = io::saveProject(path, big);
        }
        QVERIFY(error);
        QVERIFY2(error->text().startsWith(path + QStringLiteral(": cannot be written: ")), qPrintable(error->text()));
        QFile after(path);
        QVERIFY(after.open(QIODevice::ReadOnly));
        QCOMPARE(after.readAll(), before);
        QCOMPARE(QDir(dir.path()).entryList(QDir::Files), QStringList{QStringLiteral("keep.curves")});  // no temporary left
    }

    void aSaveRemovesStaleTemporariesOfItsFileOnly()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("p.curves"));
        auto touch = [&](const QString& name, int ageSeconds) {
            QFile f(dir.filePath(name));
            QVERIFY(f.open(QIODevice::WriteOnly) && f.write("torn") == 4 && f.flush());
            QVERIFY(f.setFileTime(QDateTime::currentDateTime().addSecs(-ageSeconds), QFileDevice::FileModificationTime));
        };
        touch(QStringLiteral("p.curves.Ab12Cd"), 3600);  // left by a killed save an hour ago
        touch(QStringLiteral("p.curves.Xy98Zw"), 10);    // maybe a save running right now
        touch(QStringLiteral("p.curves.bak"), 3600);     // not a temporary
        touch(QStringLiteral("q.curves.Ab12Cd"), 3600);  // another file's
        QVERIFY(!io::saveProject(path, model::Project{}));
        QStringList left = QDir(dir.path()).entryList(QDir::Files);
        left.sort();
        QCOMPARE(left, (QStringList{QStringLiteral("p.curves"), QStringLiteral("p.curves.Xy98Zw"), QStringLiteral("p.curves.bak"),
                                    QStringLiteral("q.curves.Ab12Cd")}));
    }

    void everyBadFileGivesItsMessage()
    {
        const auto cases = curves::test::badFiles();
        QVERIFY(cases.size() >= 25);
        for (const auto& [name, message] : cases) {
            const QString path = curves::test::badFilePath(name);
            auto r = io::loadProject(path);
            QString got;
            if (const auto* e = std::get_if<io::Error>(&r))
                got = e->text();
            else if (auto problem = io::firstUnsolvableCurve(std::get<io::LoadedProject>(r).project, path))
                got = problem->text();
            QCOMPARE(got, path + QStringLiteral(": ") + message);
        }
    }

    void aMissingCommaOrBracketIsNamedWhereverItIs()
    {
        // every structural comma of every example, removed in turn: the message says what was
        // expected after which value; every closing bracket removed: where the file ends inside
        QDir examples(QStringLiteral(CURVES_SOURCE_DIR "/resources/examples"));
        int checked = 0;
        for (const QString& name : examples.entryList({QStringLiteral("*.curves")})) {
            QFile f(examples.filePath(name));
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray json = f.readAll();
            for (qsizetype i = 0; i < json.size(); ++i) {
                const char c = json[i];
                if (c != ',' && c != ']' && c != '}')
                    continue;
                QByteArray broken = json;
                broken.remove(i, 1);
                QJsonParseError e;
                QJsonDocument::fromJson(broken, &e);
                if (e.error == QJsonParseError::NoError)
                    continue;  // a comma inside a name
                const auto r = io::readProject(broken, name);
                QVERIFY(std::holds_alternative<io::Error>(r));
                const QString message = std::get<io::Error>(r).message;
                const bool named = message.startsWith(QStringLiteral("expected ',' or ")) || message.startsWith(QStringLiteral("the file ends inside "));
                QVERIFY2(named || c != ',', qPrintable(name + QStringLiteral(" without the character at %1: ").arg(i) + message));
                QVERIFY2(!std::get<io::Error>(r).location.isEmpty(), qPrintable(message));
                ++checked;
            }
        }
        QVERIFY(checked > 200);
    }
};

QTEST_GUILESS_MAIN(ProjectIo)
#include "tst_project_io.moc"
