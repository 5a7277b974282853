// SVG path data: every command, absolute and relative, with implicit repeats and numbers run
// together as the grammar allows; lines and quadratics become exact cubics, S and T reflect the
// previous control, Z closes (a closed subpath without its last anchor), an elliptical arc stays
// within the tolerance of its circle; bad data is refused at its offset with the reason.

#include "io/svg_path.h"

#include "engine/bezier.h"

#include <QTest>

#include <cmath>

using namespace curves;
using engine::Vec3;

namespace {

std::vector<io::PathSubpath> parsed(const QString& d, double tolerance = 1e-9)
{
    auto r = io::parsePathData(d, tolerance);
    if (const auto* e = std::get_if<io::PathDataError>(&r)) {
        QTest::qFail(qPrintable(QStringLiteral("%1 at %2").arg(e->message).arg(e->offset)), __FILE__, __LINE__);
        return {};
    }
    return std::get<std::vector<io::PathSubpath>>(std::move(r));
}

io::PathDataError error(const QString& d)
{
    auto r = io::parsePathData(d, 1e-9);
    const auto* e = std::get_if<io::PathDataError>(&r);
    return e ? *e : io::PathDataError{-1, QString(), {}};
}

}  // namespace

class SvgPathTest final : public QObject {
    Q_OBJECT

private slots:
    void linesAndClosing()
    {
        const auto paths = parsed(QStringLiteral("M 10 20 L 30 20 H 40 V 0 Z"));
        QCOMPARE(paths.size(), std::size_t(1));
        const auto& p = paths[0].points;
        QVERIFY(paths[0].closed);
        QCOMPARE(p.size(), std::size_t(12));  // four segments, the closing line back to the start included
        QCOMPARE(p[0], Vec3(10, 20, 0));
        QCOMPARE(p[3], Vec3(30, 20, 0));
        QCOMPARE(p[6], Vec3(40, 20, 0));
        QCOMPARE(p[9], Vec3(40, 0, 0));
        QVERIFY((p[1] - Vec3(10 + 20.0 / 3, 20, 0)).norm() < 1e-14);  // straight: controls at thirds
        QVERIFY((p[11] - Vec3(40 - 30.0 * 2 / 3, 20.0 * 2 / 3, 0)).norm() < 1e-13);
    }

    void relativeRepeatsAndRunTogetherNumbers()
    {
        auto paths = parsed(QStringLiteral("m1 1 2 0 0 2"));  // a moveto's further pairs are lines
        QCOMPARE(paths[0].points.size(), std::size_t(7));
        QCOMPARE(paths[0].points[3], Vec3(3, 1, 0));
        QCOMPARE(paths[0].points[6], Vec3(3, 3, 0));
        paths = parsed(QStringLiteral("M1.5.5L-1-2e1"));
        QCOMPARE(paths[0].points.front(), Vec3(1.5, 0.5, 0));
        QCOMPARE(paths[0].points.back(), Vec3(-1, -20, 0));
        // after Z the next subpath starts where the last one did
        paths = parsed(QStringLiteral("M 5 5 h 10 v 10 z l 1 1"));
        QCOMPARE(paths.size(), std::size_t(2));
        QCOMPARE(paths[1].points.front(), Vec3(5, 5, 0));
        QCOMPARE(paths[1].points.back(), Vec3(6, 6, 0));
    }

    void smoothCurvesReflectAndQuadraticsElevateExactly()
    {
        auto paths = parsed(QStringLiteral("M0 0 C 1 1 2 1 3 0 S 5 -1 6 0"));
        QCOMPARE(paths[0].points[4], Vec3(4, -1, 0));  // 2 (3, 0) - (2, 1)
        paths = parsed(QStringLiteral("M0 0 Q 1 2 2 0 T 4 0"));
        const auto& p = paths[0].points;
        QVERIFY((p[1] - Vec3(2.0 / 3, 4.0 / 3, 0)).norm() < 1e-15);
        QVERIFY((p[2] - Vec3(4.0 / 3, 4.0 / 3, 0)).norm() < 1e-15);
        // the reflected quadratic control is (3, -2): the cubic's controls two thirds towards it
        QVERIFY((p[4] - Vec3(2 + 2.0 / 3, -4.0 / 3, 0)).norm() < 1e-15);
        const engine::CubicBezier first{p[0], p[1], p[2], p[3]};
        for (double t : {0.1, 0.5, 0.8}) {  // the quadratic (1-t)² P0 + 2t(1-t) Q + t² P2
            const Vec3 quadratic = 2 * t * (1 - t) * Vec3(1, 2, 0) + t * t * Vec3(2, 0, 0);
            QVERIFY((first.point(t) - quadratic).norm() < 1e-15);
        }
    }

    void arcsStayOnTheirEllipse()
    {
        const double tolerance = 1e-9 * 20;  // of the drawing's size
        for (const char* d : {"M 10 0 A 10 10 0 0 1 -10 0", "M 10 0 A 10 10 0 1 0 0 10", "M10 0a10 10 0 00-20 0"}) {
            const auto paths = parsed(QString::fromLatin1(d), tolerance);
            QCOMPARE(paths.size(), std::size_t(1));
            QVERIFY(paths[0].hasArcs);
            const auto& p = paths[0].points;
            QVERIFY(p.size() > 4);
            double worst = 0.0;
            for (std::size_t k = 0; k + 3 < p.size(); k += 3) {
                const engine::CubicBezier piece{p[k], p[k + 1], p[k + 2], p[k + 3]};
                for (int j = 0; j <= 20; ++j)
                    worst = std::max(worst, std::abs(piece.point(j / 20.0).norm() - 10.0));
            }
            QVERIFY2(worst <= tolerance, qPrintable(QString::number(worst)));
        }
        // a half turn through (0, 10), as the sweep flag says; a large arc the long way round
        const auto extremeY = [](const std::vector<Vec3>& points, bool highest) {
            double y = highest ? -1e300 : 1e300;
            for (std::size_t k = 0; k < points.size(); k += 3)
                y = highest ? std::max(y, points[k].y()) : std::min(y, points[k].y());
            return y;
        };
        auto half = parsed(QStringLiteral("M 10 0 A 10 10 0 0 1 -10 0"));
        QCOMPARE(half[0].points.back(), Vec3(-10, 0, 0));
        QVERIFY(extremeY(half[0].points, true) > 9.9);  // the angle grows: through (0, 10)
        auto large = parsed(QStringLiteral("M 10 0 A 10 10 0 1 0 0 10"));
        QVERIFY(extremeY(large[0].points, false) < -9.9);  // three quarters the other way: through (0, -10)
        // radii too small are enlarged to reach; a zero radius is a line
        auto tooSmall = parsed(QStringLiteral("M 0 0 A 1 1 0 0 1 10 0"));
        QCOMPARE(tooSmall[0].points.back(), Vec3(10, 0, 0));
        auto line = parsed(QStringLiteral("M 0 0 A 0 5 0 0 1 10 0"));
        QCOMPARE(line[0].points.size(), std::size_t(4));
    }

    void badDataIsRefusedWhereItIs()
    {
        io::PathDataError e = error(QStringLiteral("L 1 2"));
        QCOMPARE(e.offset, qsizetype(0));
        QCOMPARE(e.message, QStringLiteral("path data must start with M or m, got \"L\""));
        e = error(QStringLiteral("M 1"));
        QCOMPARE(e.message, QStringLiteral("expected a number, got the end"));
        e = error(QStringLiteral("M 0 0 L 1 x"));
        QCOMPARE(e.offset, qsizetype(10));
        QCOMPARE(e.message, QStringLiteral("expected a number, got \"x\""));
        e = error(QStringLiteral("M 0 0 A 1 1 0 2 0 1 1"));
        QCOMPARE(e.offset, qsizetype(14));
        QCOMPARE(e.message, QStringLiteral("expected an arc flag 0 or 1, got \"2\""));
        e = error(QStringLiteral("M 0 0 Z 1 1"));
        QCOMPARE(e.message, QStringLiteral("expected a command letter after Z, got \"1\""));
        e = error(QStringLiteral("M 0 0 L 1e999 0"));
        QCOMPARE(e.message, QStringLiteral("expected a finite number, got \"1e999\""));
    }
};

QTEST_APPLESS_MAIN(SvgPathTest)
#include "tst_svg_path.moc"
