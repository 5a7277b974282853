// NURBS to cubic Bézier pieces (engine/nurbs.h) and elliptic arcs as cubics (engine/elliptic_arc.h):
// a Bézier-knotted spline comes back bit for bit; random clamped, unclamped and uniform splines of
// degree 1 to 3 give pieces that pass through the curve's own points (de Boor) to 1e-12 and match
// the engine's B-spline spans; rational and higher-degree curves are within the tolerance asked,
// measured independently; bad knot vectors are named.

#include "engine/bspline.h"
#include "engine/elliptic_arc.h"
#include "engine/nurbs.h"
#include "support/engine_support.h"

#include <cmath>
#include <numbers>

using namespace curves::engine;
using curves::test::near;

namespace {

// The largest distance between the pieces, at 64 parameters each, and the curve at the matching
// parameters of its non-empty spans (the pieces follow the spans one to one when exact).
double exactPiecesError(const Nurbs& c, const std::vector<CubicBezier>& pieces)
{
    double worst = 0;
    std::size_t piece = 0;
    for (std::size_t k = std::size_t(c.degree); k < c.points.size(); ++k) {
        const double a = c.knots[k], b = c.knots[k + 1];
        if (!(a < b))
            continue;
        if (piece >= pieces.size())
            return INFINITY;
        for (int i = 0; i <= 64; ++i) {
            const double s = i / 64.0;
            worst = std::max(worst, (pieces[piece].point(s) - nurbsPoint(c, a + s * (b - a))).norm());
        }
        ++piece;
    }
    return piece == pieces.size() ? worst : INFINITY;
}

// The largest distance from the curve's points (300 parameters) to the polyline through the
// pieces' points (100 a piece, chords within ~1e-4 of them): how far the approximation strays,
// whatever its parameterization.
double curveToPieces(const Nurbs& c, const std::vector<CubicBezier>& pieces)
{
    std::vector<Vec3> dense;
    for (const CubicBezier& z : pieces)
        for (int i = 0; i <= 100; ++i)
            dense.push_back(z.point(i / 100.0));
    double worst = 0;
    const double a = c.knots[std::size_t(c.degree)], b = c.knots[c.points.size()];
    for (int i = 0; i <= 300; ++i) {
        const Vec3 p = nurbsPoint(c, a + (b - a) * i / 300.0);
        double nearest = INFINITY;
        for (std::size_t j = 0; j + 1 < dense.size(); ++j) {
            const Vec3 d = dense[j + 1] - dense[j];
            const double t = d.squaredNorm() > 0 ? std::clamp((p - dense[j]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
            nearest = std::min(nearest, (p - (dense[j] + t * d)).norm());
        }
        worst = std::max(worst, nearest);
    }
    return worst;
}

Nurbs randomSpline(std::mt19937_64& rng, int degree, int count, bool clamped)
{
    std::uniform_real_distribution<double> coordinate(-10, 10), step(0.1, 2.0);
    std::bernoulli_distribution repeat(0.2);
    int multiplicity = 0;
    Nurbs c;
    c.degree = degree;
    for (int i = 0; i < count; ++i)
        c.points.emplace_back(coordinate(rng), coordinate(rng), coordinate(rng));
    double u = 0;
    const std::size_t knots = std::size_t(count + degree + 1);
    while (c.knots.size() < knots) {
        const bool end = c.knots.size() <= std::size_t(degree) || c.knots.size() + std::size_t(degree) + 1 > knots;
        const bool same = (clamped && end && !c.knots.empty()) || (repeat(rng) && multiplicity < degree);
        if (!same) {
            u += step(rng);
            multiplicity = 0;
        }
        ++multiplicity;
        c.knots.push_back(u);
    }
    return c;
}

}  // namespace

class TestNurbs final : public QObject {
    Q_OBJECT
private slots:
    void bezierKnotsComeBackBitForBit()
    {
        Nurbs c;
        c.degree = 3;
        c.knots = {0, 0, 0, 0, 1, 1, 1, 2, 2, 2, 2};
        c.points = {{0.1, 0.2, 0}, {1.3, 2.7, 0}, {2.9, 3.1, 0}, {4.7, 0.3, 0}, {5.1, -1.9, 0}, {6.7, -2.3, 1.5}, {8.3, 0.1, 2}};
        QVERIFY(!nurbsProblem(c));
        const NurbsCubics r = nurbsToCubics(c, 1e-9);
        QVERIFY(r.exact);
        QCOMPARE(r.pieces.size(), std::size_t(2));
        const std::vector<Vec3> got{r.pieces[0].p0, r.pieces[0].c1, r.pieces[0].c2, r.pieces[0].p3,
                                    r.pieces[1].c1, r.pieces[1].c2, r.pieces[1].p3};
        QCOMPARE(got, c.points);
        QCOMPARE(r.pieces[1].p0, c.points[3]);
    }

    void splinesOfDegreeOneToThreeAreExact()
    {
        std::mt19937_64 rng(7);
        for (int degree = 1; degree <= 3; ++degree)
            for (const bool clamped : {true, false})
                for (int trial = 0; trial < 20; ++trial) {
                    Nurbs c = randomSpline(rng, degree, degree + 1 + trial, clamped);
                    while (nurbsProblem(c))  // repeats that leave no range to draw
                        c = randomSpline(rng, degree, degree + 1 + trial, clamped);
                    const NurbsCubics r = nurbsToCubics(c, 1e-9);
                    QVERIFY(r.exact);
                    const double error = exactPiecesError(c, r.pieces);
                    QVERIFY2(error < 1e-12 * 20, qPrintable(QStringLiteral("degree %1, %2 points: %3").arg(degree).arg(c.points.size()).arg(error)));
                }
    }

    void uniformSplinesMatchTheEngineSpans()
    {
        std::mt19937_64 rng(11);
        std::uniform_real_distribution<double> coordinate(-5, 5);
        Nurbs c;
        for (int i = 0; i < 9; ++i)
            c.points.emplace_back(coordinate(rng), coordinate(rng), 0);
        for (int i = 0; i < 13; ++i)
            c.knots.push_back(i);
        const NurbsCubics r = nurbsToCubics(c, 1e-9);
        QCOMPARE(r.pieces.size(), std::size_t(6));
        for (std::size_t k = 0; k < 6; ++k) {
            const Vec3 P[4] = {c.points[k], c.points[k + 1], c.points[k + 2], c.points[k + 3]};
            const double knots[6] = {double(k + 1), double(k + 2), double(k + 3), double(k + 4), double(k + 5), double(k + 6)};
            const CubicBezier z = bsplineSpan(P, knots);
            QVERIFY(near(r.pieces[k].c1, z.c1, 1e-13) && near(r.pieces[k].c2, z.c2, 1e-13) && near(r.pieces[k].p3, z.p3, 1e-13));
        }
    }

    void rationalCirclesAreWithinTheTolerance()
    {
        // the nine-point NURBS circle of radius 5: quarter arcs with weights 1, √2/2, 1
        const double w = std::sqrt(0.5), r = 5;
        Nurbs c;
        c.degree = 2;
        c.points = {{r, 0, 0}, {r, r, 0}, {0, r, 0}, {-r, r, 0}, {-r, 0, 0}, {-r, -r, 0}, {0, -r, 0}, {r, -r, 0}, {r, 0, 0}};
        c.weights = {1, w, 1, w, 1, w, 1, w, 1};
        c.knots = {0, 0, 0, 1, 1, 2, 2, 3, 3, 4, 4, 4};
        for (const double tolerance : {1e-3, 1e-6, 1e-9}) {
            const NurbsCubics cubics = nurbsToCubics(c, tolerance);
            QVERIFY(!cubics.exact);
            QVERIFY(cubics.maxError <= tolerance);
            double worst = 0;
            for (const CubicBezier& z : cubics.pieces)
                for (int i = 0; i <= 50; ++i)
                    worst = std::max(worst, std::abs(z.point(i / 50.0).norm() - r));
            QVERIFY2(worst <= tolerance, qPrintable(QString::number(worst)));
            QCOMPARE(cubics.pieces.front().p0, Vec3(r, 0, 0));
            QVERIFY(near(cubics.pieces.back().p3, Vec3(r, 0, 0), 1e-15));
        }
        QVERIFY(nurbsToCubics(c, 1e-9).pieces.size() > nurbsToCubics(c, 1e-3).pieces.size());
    }

    void higherDegreesAreWithinTheTolerance()
    {
        std::mt19937_64 rng(5);
        for (const int degree : {4, 5, 7}) {
            const Nurbs c = randomSpline(rng, degree, degree + 6, true);
            QVERIFY(!nurbsProblem(c));
            const NurbsCubics fine = nurbsToCubics(c, 1e-9);
            QVERIFY(!fine.exact);
            QVERIFY(fine.maxError <= 1e-9);
            const NurbsCubics r = nurbsToCubics(c, 1e-3);  // coarse enough for the polyline measure
            QVERIFY(r.pieces.size() < fine.pieces.size());
            QVERIFY2(curveToPieces(c, r.pieces) <= 1e-3, qPrintable(QString::number(curveToPieces(c, r.pieces))));
        }
    }

    void problemsAreNamed()
    {
        Nurbs c;
        c.points = {{0, 0, 0}, {1, 1, 0}, {2, 0, 0}, {3, 1, 0}};
        c.knots = {0, 0, 0, 0, 1, 1, 1};
        QCOMPARE(nurbsProblem(c).value_or(""), std::string("7 knots, expected 8 for 4 control points of degree 3"));
        c.knots = {0, 0, 0, 0, 1, 1, 0.5, 1};
        QCOMPARE(nurbsProblem(c).value_or(""), std::string("knot 7 is smaller than the one before"));
        c.knots = {0, 0, 0, 0, 0, 0, 0, 0};
        QCOMPARE(nurbsProblem(c).value_or(""), std::string("the knots leave no parameter range to draw (knot 4 equals knot 5)"));
        c.knots = {0, 0, 0, 0, 1, 1, 1, 1};
        c.weights = {1, 0, 1, 1};
        QCOMPARE(nurbsProblem(c).value_or(""), std::string("a weight is not a positive number"));
        c.weights.clear();
        c.degree = 0;
        QCOMPARE(nurbsProblem(c).value_or(""), std::string("degree 0 is not between 1 and 30"));
        c.degree = 5;
        QCOMPARE(nurbsProblem(c).value_or(""), std::string("4 control points are too few for degree 5"));
        c.degree = 1;
        c.knots = {0, 0, 1, 1, 1, 2};
        QCOMPARE(nurbsProblem(c).value_or(""), std::string("knot 3 repeats 2 times, more than the degree: the curve breaks there"));
        c.knots = {0, 0, 1, 2, 3, 3};
        QVERIFY(!nurbsProblem(c));
    }

    void arcsAreWithinTheToleranceInAnyPlane()
    {
        const Vec3 centre(1, 2, 3);
        const Vec3 u = Vec3(4, 0, 3), v = Vec3(0, 2, 0);  // a tilted ellipse, semi-axes 5 and 2
        for (const double tolerance : {1e-2, 1e-6, 1e-10})
            for (const double sweep : {2 * std::numbers::pi, -1.0, 0.3}) {
                const EllipticArc arc{centre, u, v, 0.5, sweep};
                const std::vector<CubicBezier> pieces = arcCubics(arc, tolerance);
                QVERIFY(!pieces.empty());
                QVERIFY(near(pieces.front().p0, arc.point(0.5), 1e-14));
                QVERIFY(near(pieces.back().p3, arc.point(0.5 + sweep), 1e-13));
                // every piece point lies on the ellipse within the tolerance: solve for its angle
                double worst = 0;
                for (const CubicBezier& z : pieces)
                    for (int i = 0; i <= 20; ++i) {
                        const Vec3 d = z.point(i / 20.0) - centre;
                        const double a = d.dot(u) / u.squaredNorm(), b = d.dot(v) / v.squaredNorm();
                        const double t = std::atan2(b, a);
                        worst = std::max(worst, (d - (u * std::cos(t) + v * std::sin(t))).norm());
                    }
                QVERIFY2(worst <= tolerance * 1.5, qPrintable(QStringLiteral("%1 at %2").arg(worst).arg(tolerance)));
            }
        QVERIFY(arcCubics({centre, u, v, 0, 0}, 1e-9).empty());
    }
};

QTEST_APPLESS_MAIN(TestNurbs)
#include "tst_nurbs.moc"
