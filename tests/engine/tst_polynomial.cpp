// The polynomial kind: the barycentric form agrees with a Vandermonde solve (1e-10 relative for
// modest degrees); derivatives are exact for polynomials; up to degree 3 the Bézier pieces are
// exact, above they are flagged and within approximationTolerance of the points' extent; high
// degrees warn; a polynomial too ill-conditioned for double precision is refused.

#include "engine/chapter_system.h"
#include "engine/polynomial.h"
#include "support/engine_support.h"

#include <cmath>

using namespace curves::engine;
using curves::test::buildOrFail;

namespace {

// The y range of a graph curve from dense samples: the extent the tolerance is relative to.
double sampledYRange(const PiecewiseCurve& curve)
{
    double lo = 1e300, hi = -1e300;
    for (int s = 0; s < curve.segmentCount(); ++s)
        for (int k = 0; k <= 64; ++k) {
            const double y = curve.point(s, k / 64.0).y();
            lo = std::min(lo, y);
            hi = std::max(hi, y);
        }
    return hi - lo;
}

}  // namespace

class Polynomial final : public QObject {
    Q_OBJECT
private slots:
    void barycentricFormMatchesTheVandermondeSolve()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Polynomial;
        for (int i = 0; i < 7; ++i)
            spec.points.push_back(Vec3(i * 1.3 - 2, std::sin(i * 1.7) * 3, 0));
        const Eigen::MatrixXd a = solveDense(*chapterSystem(spec, SystemForm::Vandermonde));
        const PiecewiseCurve curve = buildOrFail(spec);
        for (int s = 0; s < curve.segmentCount(); ++s)
            for (double t : {0.1, 0.5, 0.77}) {
                const Vec3 p = curve.point(s, t);
                double y = 0, power = 1;
                for (Eigen::Index k = 0; k < a.rows(); ++k, power *= p.x())
                    y += a(k, 0) * power;
                QVERIFY(std::abs(p.y() - y) <= 1e-10 * 10);
            }
    }

    void derivativesAreExactForPolynomials()
    {
        // y = 2x⁴ - x³ + 3x - 1 sampled at 5 nodes
        auto f = [](double x) { return 2 * std::pow(x, 4) - std::pow(x, 3) + 3 * x - 1; };
        auto df = [](double x) { return 8 * std::pow(x, 3) - 3 * x * x + 3; };
        auto d2f = [](double x) { return 24 * x * x - 6 * x; };
        std::vector<double> xs{-1, -0.2, 0.5, 1.1, 2}, ys;
        for (double x : xs)
            ys.push_back(f(x));
        const BarycentricPolynomial p(xs, ys);
        QCOMPARE(p.degree(), 4);
        for (double x : {-0.9, -0.2, 0.3, 1.7, 2.0}) {
            QVERIFY(std::abs(p.value(x) - f(x)) <= 1e-12 * 40);
            QVERIFY(std::abs(p.derivative(x) - df(x)) <= 1e-11 * 60);
            QVERIFY(std::abs(p.secondDerivative(x) - d2f(x)) <= 1e-10 * 100);
        }
    }

    void lowDegreesAreExactAndHighDegreesFlaggedWithinTolerance()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Polynomial;
        spec.points = {Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(3, -1, 0), Vec3(4, 1, 0)};
        const PiecewiseCurve cubic = buildOrFail(spec);
        QVERIFY(cubic.isExact());
        QCOMPARE(int(cubic.bezier().size()), 3);
        QVERIFY(cubic.warnings().empty());
        for (int s = 0; s < 3; ++s)
            QVERIFY((cubic.bezier()[std::size_t(s)].point(0.37) - cubic.point(s, 0.37)).norm() <= 1e-13);

        spec.points.clear();
        for (int i = 0; i < 12; ++i)
            spec.points.push_back(Vec3(i, (i % 3) * 2.0, 0));
        const PiecewiseCurve high = buildOrFail(spec);
        QVERIFY(!high.isExact());
        QCOMPARE(high.warnings().size(), std::size_t(1));
        QVERIFY(high.warnings()[0].find("degree 11") != std::string::npos);
        const double extent = std::hypot(11.0, sampledYRange(high));
        QVERIFY(high.approximationError() <= PiecewiseCurve::approximationTolerance * extent);
        QVERIFY(high.bezier().size() > std::size_t(high.segmentCount()));
        for (int s = 0; s < high.segmentCount(); ++s) {
            const auto pieces = high.segmentPieces(s);
            QCOMPARE(pieces.front().p0, high.point(s, 0.0));
            QVERIFY((pieces.back().p3 - high.point(s, 1.0)).norm() <= 1e-12);
            // a dense check of the drawn pieces against the exact polynomial
            for (const CubicBezier& z : pieces)
                for (double t = 0; t <= 1.0; t += 1.0 / 64) {
                    const Vec3 q = z.point(t);
                    const double x0 = spec.points[std::size_t(s)].x(), x1 = spec.points[std::size_t(s + 1)].x();
                    const double exact = high.point(s, (q.x() - x0) / (x1 - x0)).y();
                    QVERIFY(std::abs(q.y() - exact) <= 2 * PiecewiseCurve::approximationTolerance * extent);
                }
        }
    }

    void aModeratelyHighDegreeBuildsWithinTolerance()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Polynomial;
        for (int i = 0; i < 25; ++i)
            spec.points.push_back(Vec3(i * 0.5, std::cos(i * 0.3), 0));
        const PiecewiseCurve curve = buildOrFail(spec);
        const double extent = std::hypot(spec.points.back().x(), sampledYRange(curve));
        QVERIFY(std::isfinite(extent));
        QVERIFY2(curve.approximationError() <= PiecewiseCurve::approximationTolerance * extent,
                 qPrintable(QString("error %1, extent %2").arg(curve.approximationError()).arg(extent)));
        for (const CubicBezier& z : curve.bezier())
            QVERIFY(z.p0.allFinite() && z.c1.allFinite() && z.c2.allFinite() && z.p3.allFinite());
    }

    void anIllConditionedPolynomialIsRefusedNotDrawnAsNoise()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Polynomial;
        for (int i = 0; i < 60; ++i)
            spec.points.push_back(Vec3(i * 0.5, std::cos(i * 0.3), 0));
        const BuildResult r = PiecewiseCurve::build(spec);
        QVERIFY(std::holds_alternative<SpecError>(r));
        const std::string message = std::get<SpecError>(r).describe();
        QVERIFY2(message.find("points: a single polynomial through these 60 points cannot be computed reliably") == 0,
                 message.c_str());
    }
};

QTEST_APPLESS_MAIN(Polynomial)
#include "tst_polynomial.moc"
