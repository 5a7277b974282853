// The project reader's fast path and the writer's numbers: writeNumber spells every double as Qt's
// shortest 'g' did before it (the files stay byte for byte what they were); the fast path reads
// every file the writer writes, and whatever it accepts in other spellings (key order, spacing,
// number forms, escapes) it reads exactly as the thorough reader does, which takes over, with its
// message, for everything else: unknown or repeated keys, every file of the bad corpus the reader
// refuses.

#include "io/number_text.h"
#include "io/project_fast_reader.h"
#include "io/project_reader.h"
#include "io/project_writer.h"
#include "support/bad_files.h"
#include "support/random_project.h"

#include <QLocale>
#include <QRegularExpression>
#include <QTest>

#include <charconv>
#include <cstring>
#include <random>

using namespace curves;

namespace {

std::optional<model::Project> fast(const QByteArray& json, qint64 limit = io::maxTotalPoints)
{
    return io::readWellFormedProject(std::string_view(json.constData(), std::size_t(json.size())), limit);
}

// The thorough reader's document, when it reads the file without a warning.
std::optional<model::Project> thorough(const QByteArray& json, qint64 limit = io::maxTotalPoints)
{
    auto r = io::readProjectThoroughly(json, QStringLiteral("test.curves"), limit);
    const auto* loaded = std::get_if<io::LoadedProject>(&r);
    if (!loaded || !loaded->warnings.isEmpty())
        return std::nullopt;
    return loaded->project;
}

const char* const sample = R"({
  "format": "curve-designer",
  "version": 1,
  "units": "in",
  "title": "Sample",
  "curves": [
    {
      "name": "A",
      "kind": "natural",
      "closed": false,
      "parameterization": "chordal",
      "tension": 0,
      "start": {"condition": "clamped", "slope": [1, 2]},
      "end": {"condition": "natural"},
      "points": [
        [0, 0],
        [1.5, 2.25],
        [3, -1]
      ],
      "style": {"color": "#1f77b4", "width": 0.35},
      "visible": true,
      "locked": false
    },
    {
      "kind": "function",
      "start": {"condition": "clamped", "slope": 0.5},
      "points": [[0, 1], [1, 2], [2, 0]]
    },
    {
      "kind": "bezier",
      "nodes": "cs",
      "points": [[0, 0, 1], [1, 1, 1], [2, 1, 1], [3, 0, 1]],
      "dimension": 3
    }
  ]
})";

}  // namespace

class ProjectFastReader final : public QObject {
    Q_OBJECT
private slots:
    void numbersAreSpelledAsQtSpelledThem()
    {
        std::mt19937_64 rng(14);
        std::uniform_real_distribution<double> mantissa(-1.0, 1.0);
        std::uniform_int_distribution<int> exponent(-30, 30);
        int checked = 0;
        auto check = [&](double v) {
            char text[io::maxNumberText];
            const QByteArray ours(text, io::writeNumber(text, v) - text);
            const QByteArray qt = QByteArray::number(v == 0.0 ? 0.0 : v, 'g', QLocale::FloatingPointShortest);
            if (ours != qt)
                QFAIL(qPrintable(QStringLiteral("%1 written as %2, Qt wrote %3").arg(v, 0, 'g', 17).arg(QLatin1String(ours), QLatin1String(qt))));
            double back = 0.0;
            std::from_chars(ours.constData(), ours.constData() + ours.size(), back);
            QCOMPARE(back, v == 0.0 ? 0.0 : v);  // round trip, bit for bit
            ++checked;
        };
        for (double v : {0.0, -0.0, 1.0, 100.0, 1e12, 1e-5, 1e-4, 0.001, 123456.0, 1e15, 1e16, 1e17, 1e21, 1e22, 0.1,
                         5e-324, 1.7976931348623157e308, 1e100, 9007199254740993.0, 12345678901234567890.0})
            for (double s : {1.0, -1.0})
                check(s * v);
        for (int i = 0; i < 200000; ++i) {
            const double v = mantissa(rng) * std::pow(10.0, exponent(rng));
            check(v);
            check(std::round(v));             // integers, those beyond 2^53 among them
            check(std::round(v * 1e3) / 1e3); // typed decimals
            const std::uint64_t bits = rng();
            double any = 0.0;
            std::memcpy(&any, &bits, sizeof any);
            if (std::isfinite(any))
                check(any);
        }
        QVERIFY(checked > 700000);
    }

    void readsEveryFileTheWriterWrites()
    {
        std::mt19937_64 rng(3);
        for (int round = 0; round < 40; ++round) {
            const model::Project p = test::randomProject(rng, round % 2 ? 3 : 2);
            const QByteArray json = io::writeProject(p);
            const auto quick = fast(json);
            QVERIFY2(quick, "the fast path gave up on a file the writer wrote");
            QVERIFY(*quick == p);
            const auto full = thorough(json);
            QVERIFY(full);
            QVERIFY(*quick == *full);
        }
    }

    void otherSpellingsReadAsTheThoroughReaderReadsThem_data()
    {
        QTest::addColumn<QByteArray>("json");
        QTest::addColumn<bool>("fastAccepts");
        const QByteArray base = sample;
        QTest::newRow("as written") << base << true;
        QByteArray compact = base;
        compact.replace('\n', "").replace("  ", "");
        QTest::newRow("no spaces") << compact << true;
        QTest::newRow("CR LF and tabs") << QByteArray(base).replace("\n", "\r\n").replace("  ", "\t") << true;
        QTest::newRow("number spellings")
            << QByteArray(base).replace("[1.5, 2.25]", "[15e-1, 0.225E+1]").replace("[3, -1]", "[3.000, -1.0e0]").replace("\"tension\": 0", "\"tension\": -0.0")
            << true;
        QTest::newRow("a long integer") << QByteArray(base).replace("\"tension\": 0", "\"tension\": 123456789012345678901") << true;
        QTest::newRow("escapes") << QByteArray(base).replace("\"name\": \"A\"", "\"name\": \"\\u00e9t\\u00E9 \\/ \\\"q\\\" \\ud83c\\udf43\"") << true;
        QTest::newRow("non-ASCII") << QByteArray(base).replace("\"title\": \"Sample\"", "\"title\": \"Ünïcödé 葉 🍃\"") << true;
        QTest::newRow("escaped key word") << QByteArray(base).replace("\"units\": \"in\"", "\"units\": \"\\u0069n\"") << true;
        QTest::newRow("keys in another order")
            << QByteArray(base).replace("\"name\": \"A\",\n      \"kind\": \"natural\",", "\"name\": \"A\",").replace("\"locked\": false", "\"locked\": false, \"kind\": \"natural\"")
            << true;
        QTest::newRow("ends before points")
            << QByteArray(base).replace("\"kind\": \"function\",", "\"start\": {\"slope\": 0.5, \"condition\": \"clamped\"}, \"kind\": \"function\",")
                   .replace("\"start\": {\"condition\": \"clamped\", \"slope\": 0.5},\n", "")
            << true;
        QTest::newRow("nodes of another kind ignored") << QByteArray(base).replace("\"kind\": \"natural\",", "\"kind\": \"natural\", \"nodes\": \"zzz\",") << true;
        QTest::newRow("16-bit colour") << QByteArray(base).replace("#1f77b4", "#123456789abc") << true;
        QTest::newRow("named colour") << QByteArray(base).replace("#1f77b4", "steelblue") << true;
        QTest::newRow("ARGB colour") << QByteArray(base).replace("\"#1f77b4\"", "\"#ff1f77b4\"") << true;
        QTest::newRow("no curves") << QByteArray(R"({"format": "curve-designer", "version": 1, "curves": []})") << true;
        // the thorough reader warns or refuses: the fast path must leave these to it
        QTest::newRow("unknown key") << QByteArray(base).replace("\"title\"", "\"colour\": 1, \"title\"") << false;
        QTest::newRow("repeated key") << QByteArray(base).replace("\"title\"", "\"units\": \"mm\", \"title\"") << false;
        QTest::newRow("repeated inner key") << QByteArray(base).replace("{\"condition\": \"natural\"}", "{\"condition\": \"natural\", \"condition\": \"natural\"}") << false;
        QTest::newRow("mixed dimensions") << QByteArray(base).replace("[3, -1]", "[3, -1, 0]") << false;
        QTest::newRow("declared dimension differs") << QByteArray(base).replace("\"dimension\": 3", "\"dimension\": 2") << false;
        QTest::newRow("a coordinate too large") << QByteArray(base).replace("[3, -1]", "[3e12, -1]") << false;
        QTest::newRow("a number too large") << QByteArray(base).replace("[3, -1]", "[1e400, -1]") << false;
        QTest::newRow("translucent colour") << QByteArray(base).replace("#1f77b4", "#801f77b4") << false;
        QTest::newRow("clamped without slope") << QByteArray(base).replace("{\"condition\": \"natural\"}", "{\"condition\": \"clamped\"}") << false;
        QTest::newRow("trailing comma") << QByteArray(base).replace("[3, -1]\n", "[3, -1],\n") << false;
        QTest::newRow("leading zero") << QByteArray(base).replace("[3, -1]", "[03, -1]") << false;
        QTest::newRow("control character") << QByteArray(base).replace("\"Sample\"", "\"Sam\x01ple\"") << false;
        QTest::newRow("bad UTF-8 in a name") << QByteArray(base).replace("\"Sample\"", "\"Sam\x9dple\"") << false;
        QTest::newRow("bad UTF-8 in nodes of another kind") << QByteArray(base).replace("\"kind\": \"natural\",", "\"kind\": \"natural\", \"nodes\": \"\x9ds\",") << false;
        QTest::newRow("bad UTF-8 in an end before the points")
            << QByteArray(base).replace("\"kind\": \"function\",", "\"start\": {\"slope\": 0.5, \"condition\": \"\xc0\x80\"}, \"kind\": \"function\",")
                   .replace("\"start\": {\"condition\": \"clamped\", \"slope\": 0.5},\n", "")
            << false;
        QTest::newRow("an encoded surrogate in a key") << QByteArray(base).replace("\"title\"", "\"\xed\xa0\x80\": 1, \"title\"") << false;
        QTest::newRow("text after the end") << base + "x" << false;
        QTest::newRow("version 2") << QByteArray(base).replace("\"version\": 1", "\"version\": 2") << false;
        QTest::newRow("deep nodes of another kind")
            << QByteArray(base).replace("\"kind\": \"natural\",", "\"kind\": \"natural\", \"nodes\": " + QByteArray(40, '[') + QByteArray(40, ']') + ",")
            << false;
    }

    void otherSpellingsReadAsTheThoroughReaderReadsThem()
    {
        QFETCH(QByteArray, json);
        QFETCH(bool, fastAccepts);
        const auto quick = fast(json);
        QCOMPARE(quick.has_value(), fastAccepts);
        const auto full = thorough(json);
        if (quick) {
            QVERIFY2(full, "the thorough reader refuses or warns about what the fast path accepted");
            QVERIFY(*quick == *full);
        }
    }

    void thePointLimitHolds()
    {
        const QByteArray json = sample;
        QVERIFY(fast(json, 10));
        QVERIFY(!fast(json, 9));  // 3 + 3 + 4 points; a clamped end's slope is not one
    }

    void everyBadFileIsLeftToTheThoroughReader()
    {
        const auto cases = test::badFiles();
        QVERIFY(cases.size() > 20);
        for (const auto& [name, message] : cases) {
            QFile f(test::badFilePath(name));
            QVERIFY(f.open(QIODevice::ReadOnly));
            const QByteArray json = f.readAll();
            const auto full = thorough(json);  // some bad files are bad for the engine, not the reader
            const auto quick = fast(json);
            QVERIFY2(quick.has_value() == full.has_value(), qPrintable(name));
            if (quick)
                QVERIFY2(*quick == *full, qPrintable(name));
        }
    }
};

QTEST_GUILESS_MAIN(ProjectFastReader)
#include "tst_project_fast_reader.moc"
