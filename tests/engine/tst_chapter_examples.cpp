// The chapter's worked examples with the corrected figures of shared/seed/errata.md: the cubic
// through four points (14.1), the clamped three-segment function spline in both the 12-unknown
// (14.2) and the 9-unknown (14.3) form, the Hermite segment (14.5.1) and the Catmull-Rom segment
// (14.5.2). Both the assembled systems and the solved coefficients are checked, and the engine's
// O(n) curve must agree with the dense solutions. Tolerance: 1e-12 absolute (values are O(10)).

#include "engine/bezier.h"
#include "engine/chapter_system.h"
#include "support/engine_support.h"

using namespace curves::engine;
using curves::test::buildOrFail;

namespace {

constexpr double tol = 1e-12;

void compareMatrix(const Eigen::MatrixXd& actual, const Eigen::MatrixXd& expected)
{
    QCOMPARE(actual.rows(), expected.rows());
    QCOMPARE(actual.cols(), expected.cols());
    for (Eigen::Index r = 0; r < actual.rows(); ++r)
        for (Eigen::Index c = 0; c < actual.cols(); ++c)
            QVERIFY2(std::abs(actual(r, c) - expected(r, c)) <= tol,
                     qPrintable(QStringLiteral("entry (%1, %2): %3, expected %4")
                                    .arg(r).arg(c).arg(actual(r, c), 0, 'g', 17).arg(expected(r, c), 0, 'g', 17)));
}

CurveSpec functionExample()
{
    CurveSpec spec;
    spec.kind = CurveKind::Function;
    spec.points = {Vec3(0, 1, 0), Vec3(2, 2, 0), Vec3(5, 0, 0), Vec3(8, 0, 0)};
    spec.start = {EndCondition::Type::Clamped, Vec3::Zero(), 2.0};
    spec.end = {EndCondition::Type::Clamped, Vec3::Zero(), 1.0};
    return spec;
}

// Errata table 2, global form: rows a_i b_i c_i d_i.
Eigen::MatrixXd globalCoefficients()
{
    Eigen::MatrixXd m(3, 4);
    m << 1, 2, -79.0 / 76, 11.0 / 76,
         985.0 / 513, 106.0 / 171, -239.0 / 684, 61.0 / 2052,
         40.0 / 57, 77.0 / 57, -113.0 / 228, 3.0 / 76;
    return m;
}

// Errata table 2, parameterized form: rows a_i b_i c_i d_i in t = (x - x_i) / h_i.
Eigen::MatrixXd parameterizedCoefficients()
{
    Eigen::MatrixXd m(3, 4);
    m << 1, 4, -79.0 / 19, 22.0 / 19,
         2, -24.0 / 19, -117.0 / 76, 61.0 / 76,
         0, -147.0 / 76, 33.0 / 38, 81.0 / 76;
    return m;
}

}  // namespace

class ChapterExamples final : public QObject {
    Q_OBJECT
private slots:
    void cubicThroughFourPointsHasTheErrataCoefficients()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Polynomial;
        spec.points = {Vec3(-1, 2, 0), Vec3(0, 0, 0), Vec3(1, -2, 0), Vec3(2, 0, 0)};
        const auto system = chapterSystem(spec, SystemForm::Vandermonde);
        QVERIFY(system);
        Eigen::MatrixXd m(4, 4);
        m << 1, -1, 1, -1, 1, 0, 0, 0, 1, 1, 1, 1, 1, 2, 4, 8;
        compareMatrix(system->matrix, m);
        compareMatrix(system->rhs, Eigen::Vector4d(2, 0, -2, 0));
        QCOMPARE(system->unknowns, (std::vector<std::string>{"a", "b", "c", "d"}));
        compareMatrix(solveDense(*system), Eigen::Vector4d(0, -8.0 / 3, 0, 2.0 / 3));

        const PiecewiseCurve curve = buildOrFail(spec);
        QVERIFY(curve.isExact());
        QCOMPARE(curve.segmentCount(), 3);
        for (int s = 0; s < 3; ++s)
            for (double t : {0.0, 0.25, 0.5, 0.9, 1.0}) {
                const Vec3 p = curve.point(s, t);
                const double y = 2.0 / 3 * p.x() * p.x() * p.x() - 8.0 / 3 * p.x();
                QVERIFY(std::abs(p.y() - y) <= tol);
                QVERIFY((curve.bezier()[std::size_t(s)].point(t) - p).norm() <= tol);
            }
    }

    void clampedFunctionSplineGlobalSystemIsTheErrataSystem()
    {
        const auto system = chapterSystem(functionExample(), SystemForm::GlobalCubic);
        QVERIFY(system);
        Eigen::MatrixXd m = Eigen::MatrixXd::Zero(12, 12);
        m.row(0) << 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
        m.row(1) << 1, 2, 4, 8, 0, 0, 0, 0, 0, 0, 0, 0;
        m.row(2) << 0, 0, 0, 0, 1, 2, 4, 8, 0, 0, 0, 0;
        m.row(3) << 0, 0, 0, 0, 1, 5, 25, 125, 0, 0, 0, 0;
        m.row(4) << 0, 0, 0, 0, 0, 0, 0, 0, 1, 5, 25, 125;
        m.row(5) << 0, 0, 0, 0, 0, 0, 0, 0, 1, 8, 64, 512;
        m.row(6) << 0, 1, 4, 12, 0, -1, -4, -12, 0, 0, 0, 0;
        m.row(7) << 0, 0, 2, 12, 0, 0, -2, -12, 0, 0, 0, 0;
        m.row(8) << 0, 0, 0, 0, 0, 1, 10, 75, 0, -1, -10, -75;
        m.row(9) << 0, 0, 0, 0, 0, 0, 2, 30, 0, 0, -2, -30;
        m.row(10) << 0, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0;
        m.row(11) << 0, 0, 0, 0, 0, 0, 0, 0, 0, 1, 16, 192;  // not the textbook's 0 1 8 128
        compareMatrix(system->matrix, m);
        Eigen::VectorXd y(12);
        y << 1, 2, 2, 0, 0, 0, 0, 0, 0, 0, 2, 1;
        compareMatrix(system->rhs, y);
        QCOMPARE(system->rowLabels[6], std::string("C1 at x = 2"));
        QCOMPARE(system->rowLabels[11], std::string("slope at x = 8"));
        // labels are for reading: a dragged point's coordinates are rounded to 6 digits
        CurveSpec dragged = functionExample();
        dragged.points[1] = Vec3(3.846477132262052, 2.0000000000000004, 0);
        const auto labelled = chapterSystem(dragged, SystemForm::GlobalCubic, 16);
        QVERIFY(labelled);
        QCOMPARE(labelled->rowLabels[1], std::string("f0(3.84648) = 2"));
        QCOMPARE(displayNumber(-1.0 / 3.0), std::string("-0.333333"));
        QCOMPARE(displayNumber(1e-7), std::string("1e-07"));
        QCOMPARE(displayNumber(-0.0), std::string("0"));

        const Eigen::MatrixXd a = solveDense(*system);
        const Eigen::MatrixXd expected = globalCoefficients();
        for (int i = 0; i < 3; ++i)
            for (int k = 0; k < 4; ++k)
                QVERIFY2(std::abs(a(4 * i + k, 0) - expected(i, k)) <= tol, qPrintable(QString("segment %1 coefficient %2").arg(i).arg(k)));
    }

    void clampedFunctionSplineParameterizedSystemIsTheErrataSystem()
    {
        const auto system = chapterSystem(functionExample(), SystemForm::ParameterizedCubic);
        QVERIFY(system);
        Eigen::MatrixXd m = Eigen::MatrixXd::Zero(9, 9);
        m.row(0) << 1, 0, 0, 0, 0, 0, 0, 0, 0;
        m.row(1) << 1, 1, 1, 0, 0, 0, 0, 0, 0;
        m.row(2) << 1, 2, 3, -2.0 / 3, 0, 0, 0, 0, 0;
        m.row(3) << 0, 2, 6, 0, -8.0 / 9, 0, 0, 0, 0;
        m.row(4) << 0, 0, 0, 1, 1, 1, 0, 0, 0;
        m.row(5) << 0, 0, 0, 1, 2, 3, -1, 0, 0;
        m.row(6) << 0, 0, 0, 0, 2, 6, 0, -2, 0;
        m.row(7) << 0, 0, 0, 0, 0, 0, 1, 1, 1;
        m.row(8) << 0, 0, 0, 0, 0, 0, 1, 2, 3;
        compareMatrix(system->matrix, m);
        Eigen::VectorXd y(9);
        y << 4, 1, 0, 0, -2, 0, 0, 0, 3;  // the textbook prints 6 last: (8-5) times the wrong slope
        compareMatrix(system->rhs, y);

        const Eigen::MatrixXd a = solveDense(*system);
        const Eigen::MatrixXd expected = parameterizedCoefficients();
        for (int i = 0; i < 3; ++i)
            for (int k = 1; k < 4; ++k)
                QVERIFY(std::abs(a(3 * i + k - 1, 0) - expected(i, k)) <= tol);
    }

    void fastFunctionSplineMatchesTheErrataCoefficientsAndSlopes()
    {
        const PiecewiseCurve curve = buildOrFail(functionExample());
        const Eigen::MatrixXd expected = parameterizedCoefficients();
        for (int i = 0; i < 3; ++i) {
            const CubicCoefficients c = powerBasis(curve.bezier()[std::size_t(i)]);
            const double got[4] = {c.a.y(), c.b.y(), c.c.y(), c.d.y()};
            for (int k = 0; k < 4; ++k)
                QVERIFY2(std::abs(got[k] - expected(i, k)) <= tol,
                         qPrintable(QString("segment %1 coefficient %2: %3").arg(i).arg(k).arg(got[k], 0, 'g', 17)));
        }
        const double slopes[4] = {2.0, -8.0 / 19, -49.0 / 76, 1.0};
        for (int k = 0; k < 4; ++k) {
            const int s = std::min(k, 2);
            const Vec3 d = curve.derivative(s, k == 3 ? 1.0 : 0.0);
            QVERIFY(std::abs(d.y() / d.x() - slopes[k]) <= tol);
        }
        // the global form evaluated in x gives the same curve
        const Eigen::MatrixXd g = globalCoefficients();
        for (int i = 0; i < 3; ++i)
            for (double t : {0.1, 0.5, 0.7}) {
                const Vec3 p = curve.point(i, t);
                const double x = p.x();
                QVERIFY(std::abs(g(i, 0) + g(i, 1) * x + g(i, 2) * x * x + g(i, 3) * x * x * x - p.y()) <= tol);
            }
    }

    void hermiteSegmentHasTheErrataCoefficients()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Hermite;
        spec.points = {Vec3(1, 1, 0), Vec3(4, 3, 0)};
        spec.tangents = {Vec3(0, 0.75, 0), Vec3(1.0 / 3, -0.5, 0)};
        const PiecewiseCurve curve = buildOrFail(spec);
        const CubicCoefficients c = powerBasis(curve.bezier()[0]);
        QVERIFY(curves::test::near(c.a, Vec3(1, 1, 0), tol));
        QVERIFY(curves::test::near(c.b, Vec3(0, 0.75, 0), tol));
        QVERIFY(curves::test::near(c.c, Vec3(26.0 / 3, 5, 0), tol));
        QVERIFY(curves::test::near(c.d, Vec3(-17.0 / 3, -15.0 / 4, 0), tol));
        QVERIFY(curves::test::near(curve.point(0, 0.5), Vec3(2.4583333333333335, 2.15625, 0), tol));
        QVERIFY(curves::test::near(curve.derivative(0, 1.0), Vec3(1.0 / 3, -0.5, 0), tol));

        const auto system = chapterSystem(spec, SystemForm::HermiteBasis);
        QVERIFY(system);
        Eigen::Matrix4d m;
        m << 1, 0, 0, 0, 1, 1, 1, 1, 0, 1, 0, 0, 0, 1, 2, 3;
        compareMatrix(system->matrix, m);
        Eigen::Matrix<double, 4, 2> y;
        y << 1, 1, 4, 3, 0, 0.75, 1.0 / 3, -0.5;
        compareMatrix(system->rhs, y);
        Eigen::Matrix<double, 4, 2> a;
        a << 1, 1, 0, 0.75, 26.0 / 3, 5, -17.0 / 3, -15.0 / 4;
        compareMatrix(solveDense(*system), a);
    }

    void catmullRomSegmentHasTheErrataCoefficients()
    {
        CurveSpec spec;
        spec.kind = CurveKind::CatmullRom;
        spec.points = {Vec3(1, -1, 0), Vec3(1, 1, 0), Vec3(4, 3, 0), Vec3(5, -2, 0)};
        const PiecewiseCurve curve = buildOrFail(spec);
        const CubicCoefficients c = powerBasis(curve.bezier()[1]);  // the segment p_i -> p_{i+1}
        QVERIFY(curves::test::near(c.a, Vec3(1, 1, 0), tol));
        QVERIFY(curves::test::near(c.b, Vec3(1.5, 2, 0), tol));
        QVERIFY(curves::test::near(c.c, Vec3(4, 3.5, 0), tol));
        QVERIFY(curves::test::near(c.d, Vec3(-2.5, -3.5, 0), tol));
        QVERIFY(curves::test::near(curve.point(1, 0.5), Vec3(2.4375, 2.4375, 0), tol));
        QVERIFY(curves::test::near(curve.derivative(1, 1.0), Vec3(2, -1.5, 0), tol));

        // the textbook's per-axis scaled tangents (1/2, 1) and (2/3, -3/4) give another curve
        const Vec3 textbookB(0.5, 1, 0);
        QVERIFY((c.b - textbookB).norm() > 0.5);

        // cardinal with tension 0 is the same curve, and the matrix form agrees
        spec.kind = CurveKind::Cardinal;
        const PiecewiseCurve cardinal = buildOrFail(spec);
        QVERIFY(curves::test::near(cardinal.point(1, 0.5), Vec3(2.4375, 2.4375, 0), tol));
        const Vec3 p0 = spec.points[0], p1 = spec.points[1], p2 = spec.points[2], p3 = spec.points[3];
        QVERIFY(curves::test::near(c.c, 0.5 * (2 * p0 - 5 * p1 + 4 * p2 - p3), tol));
        QVERIFY(curves::test::near(c.d, 0.5 * (-p0 + 3 * p1 - 3 * p2 + p3), tol));
    }
};

QTEST_APPLESS_MAIN(ChapterExamples)
#include "tst_chapter_examples.moc"
