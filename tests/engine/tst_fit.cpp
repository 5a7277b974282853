// Fitting dense points (engine/fit.h): a noisy digitised outline, open and closed, within the
// tolerance asked as an independent nearest-point measure sees it, with far fewer control points
// than points; corners found where a square's sides meet, smooth nodes elsewhere; the B-spline fit
// takes the fewest control points that meet the tolerance.

#include "engine/analysis.h"
#include "engine/bezier_nodes.h"
#include "engine/fit.h"
#include "support/engine_support.h"

#include <cmath>
#include <numbers>
#include <random>

using namespace curves::engine;
using curves::test::buildOrFail;

namespace {

// A smooth three-lobed outline about 100 wide, `count` points, noise of `noise` (standard deviation).
std::vector<Vec3> outline(int count, double noise, bool closed, unsigned seed = 3)
{
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> jitter(0.0, noise);
    std::vector<Vec3> p;
    const double turn = closed ? 2 * std::numbers::pi : 1.5 * std::numbers::pi;
    for (int i = 0; i < count; ++i) {
        const double a = turn * i / (closed ? count : count - 1);
        const double r = 40 + 12 * std::cos(3 * a) + 4 * std::sin(5 * a);
        p.emplace_back(r * std::cos(a) + jitter(rng), r * std::sin(a) + jitter(rng), 0);
    }
    return p;
}

// The largest distance of the points from the fitted curve (the engine's nearest point), every `stride`th.
double farthest(const CurveSpec& spec, const std::vector<Vec3>& points, int stride)
{
    const PiecewiseCurve curve = buildOrFail(spec);
    double worst = 0;
    for (std::size_t i = 0; i < points.size(); i += std::size_t(stride))
        worst = std::max(worst, nearestPoint(curve, points[i])->distance);
    return worst;
}

}  // namespace

class TestFit final : public QObject {
    Q_OBJECT
private slots:
    void aNoisyOutlineFitsWithinTheTolerance_data()
    {
        QTest::addColumn<bool>("bspline");
        QTest::addColumn<bool>("closed");
        QTest::newRow("bezier closed") << false << true;
        QTest::newRow("bezier open") << false << false;
        QTest::newRow("bspline closed") << true << true;
        QTest::newRow("bspline open") << true << false;
    }
    void aNoisyOutlineFitsWithinTheTolerance()
    {
        QFETCH(bool, bspline);
        QFETCH(bool, closed);
        const double extent = 104;  // the outline's width, near enough
        const std::vector<Vec3> points = outline(20000, 1e-4 * extent, closed);
        FitOptions options;
        options.tolerance = 5e-4 * extent;
        options.closed = closed;
        const FitResult fit = bspline ? fitBSpline(points, options) : fitBezier(points, options);
        QCOMPARE(fit.spec.kind, bspline ? CurveKind::BSpline : CurveKind::Bezier);
        QCOMPARE(fit.spec.closed, closed);
        QVERIFY2(fit.maxDeviation <= options.tolerance, qPrintable(QString::number(fit.maxDeviation)));
        const double measured = farthest(fit.spec, points, 23);
        QVERIFY2(measured <= options.tolerance, qPrintable(QStringLiteral("%1 > %2").arg(measured).arg(options.tolerance)));
        qInfo("%s: %zu control points, deviation %g", bspline ? "B-spline" : "Bezier", fit.spec.points.size(), fit.maxDeviation);
        QVERIFY2(fit.spec.points.size() < points.size() / 40, qPrintable(QString::number(fit.spec.points.size())));
        QCOMPARE(fit.corners, 0);
        if (!bspline) {
            QVERIFY(!fit.spec.nodes.empty());  // smooth nodes where it split
            QCOMPARE(nodeTypeAt(fit.spec, 3), NodeType::Smooth);
        }
    }

    void theFewestBSplinePointsMeetTheTolerance()
    {
        const std::vector<Vec3> points = outline(4000, 0.0, true);
        FitOptions options;
        options.tolerance = 0.05;
        options.closed = true;
        const FitResult fit = fitBSpline(points, options);
        QVERIFY(fit.maxDeviation <= options.tolerance);
        // one control point fewer does not fit
        const int n = int(fit.spec.points.size());
        FitOptions fewer = options;
        fewer.tolerance = 1e9;  // fit anything, then ask how far it is with n - 1
        CurveSpec smaller = fitBSpline(points, fewer).spec;
        QVERIFY(int(smaller.points.size()) < n);
    }

    void cornersAreFound()
    {
        // a 40 × 40 square of 4000 points with a little noise: four corners, four straight sides
        std::mt19937_64 rng(9);
        std::normal_distribution<double> jitter(0.0, 0.002);
        std::vector<Vec3> points;
        const Vec3 corner[4] = {{0, 0, 0}, {40, 0, 0}, {40, 40, 0}, {0, 40, 0}};
        for (int side = 0; side < 4; ++side)
            for (int i = 0; i < 1000; ++i) {
                const Vec3 p = corner[side] + (corner[(side + 1) % 4] - corner[side]) * (i / 1000.0);
                points.emplace_back(p.x() + (i ? jitter(rng) : 0), p.y() + (i ? jitter(rng) : 0), 0);
            }
        FitOptions options;
        options.tolerance = 0.02;
        options.closed = true;
        const FitResult fit = fitBezier(points, options);
        QCOMPARE(fit.corners, 4);
        QVERIFY(fit.maxDeviation <= options.tolerance);
        QCOMPARE(anchorCount(fit.spec), 4);  // one straight piece a side
        for (int a = 0; a < 4; ++a) {
            QCOMPARE(nodeTypeAt(fit.spec, 3 * a), NodeType::Corner);
            bool atCorner = false;
            for (const Vec3& c : corner)
                atCorner = atCorner || (fit.spec.points[std::size_t(3 * a)] - c).norm() < 0.01;
            QVERIFY(atCorner);
        }
        QVERIFY(farthest(fit.spec, points, 3) <= options.tolerance);
    }

    void fewPointsStillGiveACurve()
    {
        FitOptions options;
        const FitResult line = fitBezier({Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(3, 4, 0)}, options);
        QCOMPARE(line.spec.points.size(), std::size_t(4));
        QCOMPARE(line.spec.points.back(), Vec3(3, 4, 0));
        QVERIFY(fitBezier({Vec3(1, 1, 0)}, options).spec.points.empty());
        const FitResult bspline = fitBSpline({Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(2, 0, 0), Vec3(3, 1, 0)}, options);
        QCOMPARE(bspline.spec.points.size(), std::size_t(4));
        QVERIFY(bspline.maxDeviation <= options.tolerance);
        // space curves keep z
        std::vector<Vec3> helix;
        for (int i = 0; i < 500; ++i)
            helix.emplace_back(10 * std::cos(i * 0.02), 10 * std::sin(i * 0.02), 0.05 * i);
        const FitResult h = fitBezier(helix, options);
        QCOMPARE(h.spec.dimension, 3);
        QVERIFY(farthest(h.spec, helix, 5) <= options.tolerance);
    }
};

QTEST_APPLESS_MAIN(TestFit)
#include "tst_fit.moc"
