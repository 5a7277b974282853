// Points from text: the layout of comma, semicolon (with decimal commas), tab and space separated
// files is detected, a header names the columns, blank lines part curves, --sample's CSV reads
// back to the very points it wrote (a curve column parting them), a line that gives no point is
// listed with its number and why, the point limit holds, and every file of the bad-points corpus
// gives its message.

#include "io/point_text.h"
#include "io/sample_csv.h"
#include "support/model_support.h"

#include <QBuffer>
#include <QDir>
#include <QFile>
#include <QTest>

using namespace curves;
using engine::Vec3;
using io::TextLayout;

namespace {

io::ImportedPoints imported(const QString& text)
{
    const TextLayout layout = io::detectLayout(text);
    const io::TextTable table = io::splitTable(text, layout);
    return io::pointsFromTable(table, io::detectColumns(table), layout);
}

}  // namespace

class PointTextTest final : public QObject {
    Q_OBJECT

private slots:
    void layoutsAreDetected()
    {
        QCOMPARE(io::detectLayout(QStringLiteral("x,y\n1.5,2\n3,4\n")), (TextLayout{TextLayout::Delimiter::Comma, false, true}));
        QCOMPARE(io::detectLayout(QStringLiteral("x;y\n1,5;2,25\n3;4\n")), (TextLayout{TextLayout::Delimiter::Semicolon, true, true}));
        QCOMPARE(io::detectLayout(QStringLiteral("1\t2\t0\n3\t4\t1\n")), (TextLayout{TextLayout::Delimiter::Tab, false, false}));
        QCOMPARE(io::detectLayout(QStringLiteral("  1.0   2.0\n 3  4e-3\n")), (TextLayout{TextLayout::Delimiter::Spaces, false, false}));
        // a header in quotes, as spreadsheets write it
        QCOMPARE(io::detectLayout(QStringLiteral("\"X\",\"Y\"\r\n1,2\r\n")), (TextLayout{TextLayout::Delimiter::Comma, false, true}));
    }

    void decimalCommasAndHeadersGivePoints()
    {
        const io::ImportedPoints p = imported(QStringLiteral("Y;X\n1,5;2,25\n-3;4e2\n"));
        QCOMPARE(p.curves.size(), std::size_t(1));
        QCOMPARE(p.curves[0].points, (std::vector{Vec3(2.25, 1.5, 0), Vec3(400, -3, 0)}));  // by the header's names
        QVERIFY(p.skipped.empty());
        // three bare columns are x, y, z
        QCOMPARE(imported(QStringLiteral("1 2 3\n4 5 6\n")).curves[0].points, (std::vector{Vec3(1, 2, 3), Vec3(4, 5, 6)}));
    }

    void blankLinesPartCurvesAndBadLinesAreListed()
    {
        const io::ImportedPoints p = imported(QStringLiteral("0,0\n1,1\n\n\n5,5\nfive,6\n7\n# a note\n8,8\n"));
        QCOMPARE(p.curves.size(), std::size_t(2));
        QCOMPARE(p.curves[0].points.size(), std::size_t(2));
        QCOMPARE(p.curves[1].points, (std::vector{Vec3(5, 5, 0), Vec3(8, 8, 0)}));
        QCOMPARE(p.skipped.size(), std::size_t(3));
        QCOMPARE(p.skipped[0].line, 6);
        QCOMPARE(p.skipped[0].why, QStringLiteral("column 1 is not a number: \"five\""));
        QCOMPARE(p.skipped[1].line, 7);
        QCOMPARE(p.skipped[1].why, QStringLiteral("expected at least 2 columns, got 1"));
        QCOMPARE(p.skipped[2].line, 8);
        QCOMPARE(p.pointCount, qint64(4));
    }

    void sampleOutputReadsBack()
    {
        model::Project project;
        project.curves.push_back(test::makeCurve(engine::CurveKind::CatmullRom, {Vec3(0, 0, 0), Vec3(1.1, 2, 0), Vec3(3, -0.7, 0)}));
        project.curves.push_back(test::makeCurve(engine::CurveKind::Natural, {Vec3(5, 5, 1), Vec3(6, 7, 2), Vec3(9, 4, -1)}));
        project.curves.back().spec.dimension = 3;
        QBuffer buffer;
        buffer.open(QIODevice::WriteOnly);
        QVERIFY(!io::writeSamples(project, 7, buffer, QStringLiteral("test")));
        const QString text = QString::fromUtf8(buffer.data());
        const TextLayout layout = io::detectLayout(text);
        const io::TextTable table = io::splitTable(text, layout);
        const io::TextColumns columns = io::detectColumns(table);
        QCOMPARE(columns, (io::TextColumns{3, 4, 5, 0}));
        const io::ImportedPoints p = io::pointsFromTable(table, columns, layout);
        QCOMPARE(p.curves.size(), std::size_t(2));
        QVERIFY(p.skipped.empty());
        for (std::size_t i = 0; i < 2; ++i) {
            QCOMPARE(p.curves[i].name, QString::number(i));
            const engine::BuildResult built = engine::PiecewiseCurve::build(project.curves[i].spec);
            std::vector<Vec3> written;
            std::get<engine::PiecewiseCurve>(built).forEachSample(7, [&](int, double, const Vec3& q) { written.push_back(q); });
            QCOMPARE(p.curves[i].points, written);  // bit for bit: the shortest round-trip numbers
        }
    }

    void thePointLimitHolds()
    {
        const QString text = QStringLiteral("0,0\n1,1\n2,2\n3,3\n");
        const TextLayout layout = io::detectLayout(text);
        const io::TextTable table = io::splitTable(text, layout);
        const io::ImportedPoints p = io::pointsFromTable(table, io::detectColumns(table), layout, 3);
        QCOMPARE(p.pointCount, qint64(3));
        QCOMPARE(p.skipped.size(), std::size_t(1));
        QCOMPARE(p.skipped[0].line, 4);
        QCOMPARE(p.skipped[0].why, QStringLiteral("more than 3 points: the rest is not read"));
    }

    void everyBadFileGivesItsMessage()
    {
        const QString dir = QStringLiteral(CURVES_TEST_DATA "/bad-points/");
        QFile list(dir + QStringLiteral("expected.tsv"));
        QVERIFY(list.open(QIODevice::ReadOnly | QIODevice::Text));
        int cases = 0;
        for (const QByteArray& line : list.readAll().split('\n')) {
            if (line.isEmpty() || line.startsWith('#'))
                continue;
            const int tab = line.indexOf('\t');
            const QString path = dir + QString::fromUtf8(line.left(tab));
            const auto result = io::importPointsFile(path, engine::CurveKind::CatmullRom);
            const auto* e = std::get_if<io::Error>(&result);
            QVERIFY2(e, qPrintable(path));
            QCOMPARE(e->text(), path + QStringLiteral(": ") + QString::fromUtf8(line.mid(tab + 1)));
            ++cases;
        }
        QVERIFY(cases >= 10);
        QCOMPARE(QDir(dir).entryList(QDir::Files).size(), cases + 1);  // every file has its message
    }
};

QTEST_MAIN(PointTextTest)
#include "tst_point_text.moc"
