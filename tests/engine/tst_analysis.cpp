// Geometry queries against closed forms and brute force:
//  - arc length of straight segments, of a parabola (sqrt(5)/2 + asinh(2)/4) and of a closed spline
//    through 720 points on a circle (2 pi r), to 1e-9 relative or the spline's own error;
//  - curvature of a circle-approximating spline (1/r) and its sign; a cusp gives 0, not NaN;
//  - torsion and principal normal: exact on the twisted cubic (t, t², t³) (1e-12), a helix's
//    constant curvature a/(a²+c²) and torsion c/(a²+c²) through an interpolating spline (O(h²)),
//    0 on plane curves and straight lines; their sampled maxima;
//  - bounding boxes contain dense samples and touch them on every side (1e-9);
//  - the nearest point is no farther than any of 2000 samples per segment;
//  - a flattened polyline stays within its tolerance of the curve;
//  - splitting and sub-segments reproduce the original curve (1e-14).

#include "engine/analysis.h"
#include "support/engine_support.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <random>

using namespace curves::engine;
using curves::test::buildOrFail;
using curves::test::near;

namespace {

CurveSpec circle(int n, double r)
{
    CurveSpec spec;
    spec.kind = CurveKind::Natural;
    spec.closed = true;
    for (int i = 0; i < n; ++i) {
        const double a = 2 * std::numbers::pi * i / n;
        spec.points.push_back(Vec3(r * std::cos(a), r * std::sin(a), 0));
    }
    return spec;
}

double distanceToPolyline(const Vec3& p, const std::vector<Vec3>& line)
{
    double best = 1e300;
    for (std::size_t i = 0; i + 1 < line.size(); ++i) {
        const Vec3 d = line[i + 1] - line[i];
        const double s = d.squaredNorm() > 0 ? std::clamp((p - line[i]).dot(d) / d.squaredNorm(), 0.0, 1.0) : 0.0;
        best = std::min(best, (p - (line[i] + s * d)).norm());
    }
    return best;
}

}  // namespace

class Analysis final : public QObject {
    Q_OBJECT
private slots:
    void arcLengthOfStraightSegmentsIsTheirLength()
    {
        CurveSpec spec;
        spec.kind = CurveKind::CatmullRom;
        spec.points = {Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(6, 8, 0), Vec3(9, 12, 0)};
        const PiecewiseCurve curve = buildOrFail(spec);
        QVERIFY(std::abs(arcLength(curve) - 15.0) <= 1e-9 * 15);
        QVERIFY(std::abs(arcLength(curve, 1) - 5.0) <= 1e-9 * 5);
    }

    void arcLengthOfAParabolaMatchesItsClosedForm()
    {
        CurveSpec spec;  // (t, t²) as a cubic Bézier
        spec.kind = CurveKind::Bezier;
        spec.points = {Vec3(0, 0, 0), Vec3(1.0 / 3, 0, 0), Vec3(2.0 / 3, 1.0 / 3, 0), Vec3(1, 1, 0)};
        const PiecewiseCurve curve = buildOrFail(spec);
        const double exact = std::sqrt(5.0) / 2 + std::asinh(2.0) / 4;
        QVERIFY2(std::abs(arcLength(curve) - exact) <= 1e-12 * exact, qPrintable(QString::number(arcLength(curve) - exact)));
    }

    void arcLengthOfACircleSplineApproachesTwoPiR()
    {
        const PiecewiseCurve curve = buildOrFail(circle(720, 50.0));
        const double exact = 2 * std::numbers::pi * 50.0;
        QVERIFY2(std::abs(arcLength(curve) - exact) <= 1e-9 * exact, qPrintable(QString::number(arcLength(curve) - exact)));
    }

    void curvatureOfACircleIsOneOverRadiusAndSigned()
    {
        const PiecewiseCurve ccw = buildOrFail(circle(360, 20.0));
        for (int s = 0; s < ccw.segmentCount(); s += 37)
            QVERIFY(std::abs(curvature(ccw, s, 0.4) - 1.0 / 20) <= 1e-6);
        CurveSpec reversed = circle(360, 20.0);
        std::reverse(reversed.points.begin(), reversed.points.end());
        QVERIFY(curvature(buildOrFail(reversed), 5, 0.5) < 0);
        CurveSpec helix;  // 3-D: magnitude only
        helix.kind = CurveKind::Natural;
        helix.dimension = 3;
        for (int i = 0; i < 200; ++i) {
            const double a = i * 0.05;
            helix.points.push_back(Vec3(3 * std::cos(a), 3 * std::sin(a), 0.4 * a));
        }
        const double k = 3.0 / (9.0 + 0.16);  // r / (r² + c²)
        const double got = curvature(buildOrFail(helix), 100, 0.5);
        // the spline interpolates the helix, so its curvature is within O(h²) of the helix's
        QVERIFY2(std::abs(got - k) <= 2e-4 * k, qPrintable(QString("%1 vs %2").arg(got, 0, 'g', 12).arg(k, 0, 'g', 12)));
    }

    void torsionAndNormalOfTheTwistedCubicAreExact()
    {
        // (t, t², t³) on [0, 1] is one cubic: Bézier controls from its power form
        CurveSpec spec;
        spec.kind = CurveKind::Bezier;
        spec.dimension = 3;
        spec.points = {Vec3(0, 0, 0), Vec3(1.0 / 3, 0, 0), Vec3(2.0 / 3, 1.0 / 3, 0), Vec3(1, 1, 1)};
        const PiecewiseCurve cubic = buildOrFail(spec);
        for (double t : {0.0, 0.25, 0.5, 0.8, 1.0}) {
            // r' = (1, 2t, 3t²), r'' = (0, 2, 6t), r''' = (0, 0, 6): r' x r'' = (6t², -6t, 2)
            const double cross2 = 36 * t * t * t * t + 36 * t * t + 4;
            QVERIFY(std::abs(torsion(cubic, 0, t) - 12.0 / cross2) <= 1e-12 * (12.0 / cross2));
            const double speed = std::sqrt(1 + 4 * t * t + 9 * t * t * t * t);
            const double kappa = std::sqrt(cross2) / (speed * speed * speed);
            QVERIFY(std::abs(curvature(cubic, 0, t) - kappa) <= 1e-12 * kappa);
            const Vec3 d1(1, 2 * t, 3 * t * t), b(6 * t * t, -6 * t, 2);
            const Vec3 expected = b.cross(d1).normalized();
            QVERIFY((principalNormal(cubic, 0, t) - expected).norm() <= 1e-12);
            QVERIFY(std::abs(principalNormal(cubic, 0, t).dot(d1)) <= 1e-12);  // normal to the tangent
        }
    }

    void aHelixHasItsConstantCurvatureAndTorsion()
    {
        const double a = 3.0, c = 0.4;
        CurveSpec helix;
        helix.kind = CurveKind::Natural;
        helix.dimension = 3;
        for (int i = 0; i < 400; ++i) {
            const double u = i * 0.05;
            helix.points.push_back(Vec3(a * std::cos(u), a * std::sin(u), c * u));
        }
        const PiecewiseCurve curve = buildOrFail(helix);
        const double kappa = a / (a * a + c * c), tau = c / (a * a + c * c);
        // away from the free ends, the interpolant's torsion is within O(h²) of the helix's
        for (int s = 100; s < 300; s += 17)
            for (double t : {0.0, 0.5}) {
                QVERIFY2(std::abs(torsion(curve, s, t) - tau) <= 5e-3 * tau,
                         qPrintable(QString("segment %1: %2 vs %3").arg(s).arg(torsion(curve, s, t), 0, 'g', 12).arg(tau, 0, 'g', 12)));
                QVERIFY2(std::abs(curvature(curve, s, t) - kappa) <= 1e-3 * kappa,  // h² = 2.5e-3
                         qPrintable(QString("segment %1 t %4: %2 vs %3").arg(s).arg(curvature(curve, s, t), 0, 'g', 12).arg(kappa, 0, 'g', 12).arg(t)));
                // the normal points to the axis: horizontal, towards (0, 0, z)
                const Vec3 p = curve.point(s, t), n = principalNormal(curve, s, t);
                QVERIFY((n - Vec3(-p.x(), -p.y(), 0).normalized()).norm() <= 1e-3);
            }
        // the left-handed mirror image has the opposite torsion
        CurveSpec mirrored = helix;
        for (Vec3& p : mirrored.points)
            p.z() = -p.z();
        QVERIFY(torsion(buildOrFail(mirrored), 200, 0.5) < 0);
        const CurvatureExtremes e = curvatureExtremes(curve);
        QVERIFY(e.maxCurvature >= kappa && e.maxTorsion >= tau);  // the free ends bend more
    }

    void planeCurvesAndLinesHaveNoTorsion()
    {
        const PiecewiseCurve plane = buildOrFail(circle(36, 5.0));
        QCOMPARE(torsion(plane, 3, 0.3), 0.0);
        QCOMPARE(curvatureExtremes(plane).maxTorsion, 0.0);
        QVERIFY(std::abs(curvatureExtremes(plane).maxCurvature - 0.2) <= 1e-3);
        CurveSpec line;
        line.kind = CurveKind::CatmullRom;
        line.dimension = 3;
        line.points = {Vec3(0, 0, 0), Vec3(1, 1, 1), Vec3(2, 2, 2), Vec3(3, 3, 3)};
        const PiecewiseCurve straight = buildOrFail(line);
        QCOMPARE(torsion(straight, 1, 0.5), 0.0);
        QCOMPARE(principalNormal(straight, 1, 0.5), Vec3(0, 0, 0));
        const CurvatureExtremes none = curvatureExtremes(straight);
        QCOMPARE(none.maxCurvature, 0.0);
        QCOMPARE(none.maxTorsion, 0.0);
    }

    void curvatureAtACuspIsZeroNotNan()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Bezier;
        spec.points = {Vec3(0, 0, 0), Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 0, 0)};
        const double k = curvature(buildOrFail(spec), 0, 0.0);
        QCOMPARE(k, 0.0);
    }

    void boxesOfPiecesAndPointsUniteAndAnEmptyBoxContainsNothing()
    {
        const Box empty;
        QVERIFY(empty.isEmpty());
        QVERIFY(!empty.contains(Vec3::Zero()));
        std::mt19937_64 rng(32);
        const PiecewiseCurve curve = buildOrFail(curves::test::randomSpec(rng, CurveKind::CatmullRom, false, 30, 2));
        const std::span<const CubicBezier> all(curve.bezier());
        Box united = boundingBox(all.first(10));
        united.include(boundingBox(all.subspan(10)));
        const Box whole = boundingBox(curve);
        QCOMPARE(united.min, whole.min);
        QCOMPARE(united.max, whole.max);
        const std::vector<Vec3> points{Vec3(1, -2, 0), Vec3(-3, 4, 5)};
        const Box b = boundingBox(std::span<const Vec3>(points));
        QCOMPARE(b.min, Vec3(-3, -2, 0));
        QCOMPARE(b.max, Vec3(1, 4, 5));
        QVERIFY(boundingBox(PiecewiseCurve()).isEmpty());
        // the control points' box holds the tight one
        const Box hull = controlBox(all);
        QVERIFY((hull.min.array() <= whole.min.array()).all() && (hull.max.array() >= whole.max.array()).all());
    }

    void flatteningOnePieceStaysWithinTheTolerance()
    {
        const CubicBezier z{Vec3(0, 0, 0), Vec3(1, 3, 0), Vec3(3, -2, 0), Vec3(4, 1, 0)};
        for (double tol : {0.1, 1e-3, 1e-6}) {
            std::vector<Vec3> line{z.p0};
            flattenPiece(z, tol, [&line](const Vec3& p) { line.push_back(p); });
            QCOMPARE(line.back(), z.p3);
            for (int k = 0; k <= 1000; ++k) {  // every curve point is near some chord
                const Vec3 p = z.point(k / 1000.0);
                double best = 1e300;
                for (std::size_t i = 1; i < line.size(); ++i)
                    best = std::min(best, distanceToChord(p, line[i - 1], line[i]));
                QVERIFY(best <= tol * 1.0000001);
            }
        }
    }

    void boundingBoxIsTight()
    {
        std::mt19937_64 rng(31);
        for (CurveKind kind : allCurveKinds) {
            const CurveSpec spec = curves::test::randomSpec(rng, kind, false, kind == CurveKind::Polynomial ? 4 : 20, 3);
            const PiecewiseCurve curve = buildOrFail(spec);
            const Box box = boundingBox(curve);
            Vec3 lo = Vec3::Constant(1e300), hi = Vec3::Constant(-1e300);
            for (int s = 0; s < curve.segmentCount(); ++s)
                for (int k = 0; k <= 4000; ++k) {
                    const Vec3 p = curve.point(s, k / 4000.0);
                    QVERIFY(box.contains(p, 1e-9));
                    lo = lo.cwiseMin(p);
                    hi = hi.cwiseMax(p);
                }
            QVERIFY2(near(lo, box.min, 1e-6) && near(hi, box.max, 1e-6), kindName(kind).data());
        }
    }

    void nearestPointBeatsEverySample()
    {
        std::mt19937_64 rng(32);
        std::uniform_real_distribution<double> u(-20, 60);
        for (CurveKind kind : {CurveKind::Natural, CurveKind::Bezier, CurveKind::CatmullRom, CurveKind::Polynomial}) {
            const CurveSpec spec = curves::test::randomSpec(rng, kind, false, kind == CurveKind::Polynomial ? 6 : 16, 2);
            const PiecewiseCurve curve = buildOrFail(spec);
            for (int q = 0; q < 20; ++q) {
                const Vec3 query(u(rng), u(rng), 0);
                const auto found = nearestPoint(curve, query);
                QVERIFY(found);
                QVERIFY(near(found->point, curve.point(found->segment, found->t), 1e-12));
                QVERIFY(std::abs(found->distance - (found->point - query).norm()) <= 1e-12);
                double brute = 1e300;
                for (int s = 0; s < curve.segmentCount(); ++s)
                    for (int k = 0; k <= 2000; ++k)
                        brute = std::min(brute, (curve.point(s, k / 2000.0) - query).norm());
                QVERIFY2(found->distance <= brute + 1e-9, qPrintable(QString("%1 > %2").arg(found->distance).arg(brute)));
            }
        }
        QVERIFY(!nearestPoint(PiecewiseCurve(), Vec3::Zero()));
    }

    void nearestPointInPlaneIgnoresHeight()
    {
        CurveSpec spec;  // a straight 3-D line high above the plane, from (0, 0, 50) to (10, 0, 50)
        spec.kind = CurveKind::CatmullRom;
        spec.dimension = 3;
        spec.points = {Vec3(0, 0, 50), Vec3(10, 0, 50)};
        const PiecewiseCurve curve = buildOrFail(spec);
        const auto above = nearestPoint(curve, Vec3(4, 1, 0), 2);
        QVERIFY(above);
        QVERIFY(std::abs(above->distance - 1.0) < 1e-9);
        QVERIFY(std::abs(above->point.x() - 4.0) < 1e-9);
        QVERIFY(std::abs(nearestPoint(curve, Vec3(4, 1, 0))->distance - std::hypot(1.0, 50.0)) < 1e-9);
        // from the front (y left out) the line is 50 - 3 away from (4, 1, 3); from the right (x left
        // out) every point of it is at the same distance, sqrt(1 + 47²)
        QVERIFY(std::abs(nearestPoint(curve, Vec3(4, 1, 3), 1)->distance - 47.0) < 1e-9);
        QVERIFY(std::abs(nearestPoint(curve, Vec3(4, 1, 3), 1)->point.x() - 4.0) < 1e-9);
        QVERIFY(std::abs(nearestPoint(curve, Vec3(4, 1, 3), 0)->distance - std::hypot(1.0, 47.0)) < 1e-9);
    }

    // Points on looping Hermite curves (long random tangents make tight bends and near-cusps,
    // where plain Newton from a coarse sample stalled on a neighbouring stationary point): each
    // point of the curve is found on it.
    void nearestPointFindsEveryPointOfALoopingCurve()
    {
        std::mt19937_64 rng(7);
        for (int k = 0; k < 200; ++k) {
            const PiecewiseCurve curve = buildOrFail(curves::test::randomSpec(rng, CurveKind::Hermite, false, 10, k % 2 ? 3 : 2));
            for (int s = 0; s < curve.segmentCount(); ++s)
                for (double t : {0.0, 0.21, 0.5, 0.83, 1.0}) {
                    const auto found = nearestPoint(curve, curve.point(s, t));
                    QVERIFY(found);
                    QVERIFY2(found->distance < 1e-9, qPrintable(QStringLiteral("curve %1, segment %2, t %3: %4 away")
                                                                    .arg(k).arg(s).arg(t).arg(found->distance)));
                }
        }
    }

    // y = x² as a cubic Bézier (x = t): arc length between two places against the closed form
    // F(x) = x sqrt(1 + 4x²) / 2 + asinh(2x) / 4, in either order and across segments; the
    // curvature at the vertex is 2 (|y''| / (1 + y'²)^(3/2) at x = 0).
    void parabolaArcAndVertexCurvatureMatchClosedForms()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Bezier;
        spec.points = {Vec3(-1, 1, 0), Vec3(-2.0 / 3, 1.0 / 3, 0), Vec3(-1.0 / 3, 0, 0), Vec3(0, 0, 0),
                       Vec3(1.0 / 3, 0, 0), Vec3(2.0 / 3, 1.0 / 3, 0), Vec3(1, 1, 0)};
        const PiecewiseCurve curve = buildOrFail(spec);
        const auto F = [](double x) { return x * std::sqrt(1 + 4 * x * x) / 2 + std::asinh(2 * x) / 4; };
        QVERIFY(std::abs(arcLength(curve, 1, 0.25, 1, 0.75) - (F(0.75) - F(0.25))) < 1e-12);
        QVERIFY(std::abs(arcLength(curve, 1, 0.75, 1, 0.25) - (F(0.75) - F(0.25))) < 1e-12);
        QVERIFY(std::abs(arcLength(curve, 0, 0.5, 1, 0.5) - (F(0.5) - F(-0.5))) < 1e-12);
        QVERIFY(std::abs(arcLength(curve, 0, 0.0, 1, 1.0) - arcLength(curve)) < 1e-12);
        QCOMPARE(arcLength(curve, 1, 0.3, 1, 0.3), 0.0);
        QVERIFY(std::abs(curvature(curve, 1, 0.0) - 2.0) < 1e-12);
        QVERIFY(std::abs(curvature(curve, 0, 1.0) - 2.0) < 1e-12);
    }

    void flattenedPolylineStaysWithinTolerance()
    {
        std::mt19937_64 rng(33);
        const CurveSpec spec = curves::test::randomSpec(rng, CurveKind::Natural, true, 12, 2);
        const PiecewiseCurve curve = buildOrFail(spec);
        for (double tol : {1.0, 0.1, 0.001}) {
            const std::vector<Vec3> line = flatten(curve, tol);
            QVERIFY(line.size() >= std::size_t(curve.segmentCount() + 1));
            QCOMPARE(line.front(), curve.bezier().front().p0);
            QCOMPARE(line.back(), curve.bezier().back().p3);
            for (int s = 0; s < curve.segmentCount(); ++s)
                for (double t = 0; t <= 1.0; t += 0.05)
                    QVERIFY(distanceToPolyline(curve.point(s, t), line) <= tol * 1.000001);
        }
        QVERIFY(flatten(buildOrFail(spec), 0.1).size() < flatten(buildOrFail(spec), 0.001).size());
    }

    void splittingReproducesTheCurve()
    {
        const CubicBezier z{Vec3(0, 0, 0), Vec3(1, 3, 1), Vec3(4, -1, 2), Vec3(5, 2, 0)};
        const auto [left, right] = z.split(0.3);
        QCOMPARE(left.p3, right.p0);
        for (double s : {0.0, 0.25, 0.5, 1.0}) {
            QVERIFY(near(left.point(s), z.point(0.3 * s), 1e-14 * 10));
            QVERIFY(near(right.point(s), z.point(0.3 + 0.7 * s), 1e-14 * 10));
        }
        const CubicBezier mid = z.subsegment(0.2, 0.6);
        QVERIFY(near(mid.point(0.5), z.point(0.4), 1e-14 * 10));
        QCOMPARE(mid.p0, z.point(0.2));
        QCOMPARE(mid.p3, z.point(0.6));
    }
};

QTEST_APPLESS_MAIN(Analysis)
#include "tst_analysis.moc"
