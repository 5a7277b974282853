// Hobby's splines (engine/hobby.h) against MetaPost, the algorithm's reference implementation,
// and against the properties Hobby states: four points on a circle give the circle within the
// cubic approximation's radial error (2.7e-4 of the radius), collinear points a straight line,
// similar point sets similar curves, a given direction is kept, a higher tension pulls the
// handles in. MetaPost's figures (tests/data/golden/hobby_metapost.txt, made by
// tests/data/tools/make_hobby_reference.py) must be met to 1e-9 of the drawing's size where
// MetaPost computed in doubles, 1e-4 where it had to use its scaled numbers (an open end whose
// first segment has a tension other than 1, which MetaPost 2.02's doubles solve wrongly).

#include "engine/chapter_system.h"
#include "engine/hobby.h"
#include "engine/validate.h"
#include "support/engine_support.h"
#include "support/reference_lines.h"

#include <Eigen/Geometry>

#include <cmath>
#include <numbers>
#include <sstream>

using namespace curves::engine;
using curves::test::buildOrFail;

namespace {

struct ReferenceCase {
    std::string name;
    CurveSpec spec;
    std::vector<CubicBezier> pieces;
    double tolerance = 0.0;  // of the drawing's size: 1e-9 from MetaPost's doubles, 1e-4 from its scaled numbers
};

std::vector<ReferenceCase> readReference()
{
    std::vector<ReferenceCase> cases;
    curves::test::forEachReferenceLine(QStringLiteral(CURVES_TEST_DATA "/golden/hobby_metapost.txt"),
                                       [&](const std::string& word, std::istringstream& in, const std::string&) {
        if (word == "case") {
            ReferenceCase c;
            std::string closed, curl, numbers, tolerance;
            in >> c.name >> closed >> curl >> numbers >> tolerance;
            c.tolerance = std::stod(tolerance.substr(10));
            c.spec.kind = CurveKind::Hobby;
            c.spec.closed = closed == "closed=1";
            const std::string curls = curl.substr(5);
            c.spec.start.curl = std::stod(curls.substr(0, curls.find(',')));
            c.spec.end.curl = std::stod(curls.substr(curls.find(',') + 1));
            cases.push_back(std::move(c));
        } else if (word == "point") {
            CurveSpec& s = cases.back().spec;
            double x, y, t;
            std::string tension, dir;
            in >> x >> y >> tension >> t;
            s.points.emplace_back(x, y, 0.0);
            s.tensions.push_back(t);
            Vec3 d = Vec3::Zero();
            if (in >> dir && dir == "dir")
                in >> d.x() >> d.y();
            s.tangents.push_back(d);
        } else if (word == "piece") {
            CubicBezier z;
            for (Vec3* p : {&z.p0, &z.c1, &z.c2, &z.p3}) {
                in >> p->x() >> p->y();
                p->z() = 0.0;
            }
            cases.back().pieces.push_back(z);
        }
    });
    return cases;
}

double sizeOf(const std::vector<Vec3>& points)
{
    Eigen::AlignedBox3d box;
    for (const Vec3& p : points)
        box.extend(p);
    return box.diagonal().norm();
}

double largestGap(const CubicBezier& a, const CubicBezier& b)
{
    return std::max({(a.p0 - b.p0).norm(), (a.c1 - b.c1).norm(), (a.c2 - b.c2).norm(), (a.p3 - b.p3).norm()});
}

CurveSpec hobby(std::vector<Vec3> points, bool closed)
{
    CurveSpec s;
    s.kind = CurveKind::Hobby;
    s.closed = closed;
    s.points = std::move(points);
    return s;
}

}  // namespace

class HobbySplines final : public QObject {
    Q_OBJECT
private slots:
    void matchesMetaPost()
    {
        const std::vector<ReferenceCase> cases = readReference();
        QVERIFY(cases.size() >= 21);
        for (const ReferenceCase& c : cases) {
            BuildResult built = PiecewiseCurve::build(c.spec);
            QVERIFY2(std::holds_alternative<PiecewiseCurve>(built), c.name.c_str());
            const PiecewiseCurve& curve = std::get<PiecewiseCurve>(built);
            QCOMPARE(curve.bezier().size(), c.pieces.size());
            const double tolerance = c.tolerance * sizeOf(c.spec.points);
            for (std::size_t k = 0; k < c.pieces.size(); ++k) {
                const double gap = largestGap(curve.bezier()[k], c.pieces[k]);
                QVERIFY2(gap <= tolerance, qPrintable(QStringLiteral("%1, piece %2: %3 from MetaPost's")
                                                          .arg(QString::fromStdString(c.name)).arg(k).arg(gap)));
            }
        }
    }

    void fourPointsOnACircleGiveTheCircle()
    {
        const double r = 7.5;
        const Vec3 centre(3, -2, 0);
        std::vector<Vec3> points;
        for (int k = 0; k < 4; ++k)
            points.push_back(centre + r * Vec3(std::cos(k * std::numbers::pi / 2), std::sin(k * std::numbers::pi / 2), 0));
        const PiecewiseCurve curve = buildOrFail(hobby(points, true));
        double worst = 0.0;
        curve.forEachSample(200, [&](int, double, const Vec3& p) { worst = std::max(worst, std::abs((p - centre).norm() - r)); });
        // the radial error of the four-arc cubic circle (handles 0.5523 r) is 2.7e-4 r
        QVERIFY2(worst <= 2.75e-4 * r, qPrintable(QString::number(worst / r)));
        QVERIFY(worst >= 2.6e-4 * r);  // and it is that approximation, not a better or worse one
    }

    void collinearPointsGiveAStraightLine()
    {
        const Vec3 from(1, 2, 0), along = Vec3(3, 4, 0).normalized();
        std::vector<Vec3> points;
        for (double s : {0.0, 0.5, 4.0, 4.2, 9.0, 30.0})
            points.push_back(from + s * along);
        for (double curl : {0.0, 1.0, 7.0}) {
            CurveSpec spec = hobby(points, false);
            spec.start.curl = spec.end.curl = curl;
            const PiecewiseCurve curve = buildOrFail(spec);
            for (const CubicBezier& z : curve.bezier())
                for (const Vec3& p : {z.c1, z.c2}) {
                    const Vec3 off = (p - from) - (p - from).dot(along) * along;
                    QVERIFY(off.norm() <= 1e-13 * 30.0);
                    QVERIFY((p - z.p0).dot(along) >= 0.0 && (z.p3 - p).dot(along) >= 0.0);  // no backtracking
                }
        }
    }

    void similarPointsGiveSimilarCurves()
    {
        std::mt19937_64 rng(15);
        for (bool closed : {false, true}) {
            CurveSpec spec = hobby(curves::test::randomPath(rng, 12, 2), closed);
            spec.tensions.assign(12, 1.0);
            spec.tensions[3] = 2.0;
            spec.tangents.assign(12, Vec3::Zero());
            spec.tangents[5] = Vec3(1, 1, 0);
            const double angle = 0.7, scale = 3.5;
            const Eigen::Matrix3d rotation = Eigen::AngleAxisd(angle, Vec3::UnitZ()).toRotationMatrix();
            const Vec3 shift(-4, 11, 0);
            auto map = [&](const Vec3& p) -> Vec3 { return scale * (rotation * p) + shift; };
            CurveSpec moved = spec;
            for (Vec3& p : moved.points)
                p = map(p);
            moved.tangents[5] = rotation * spec.tangents[5];
            const PiecewiseCurve a = buildOrFail(spec), b = buildOrFail(moved);
            const double tolerance = 1e-12 * scale * sizeOf(spec.points);
            for (std::size_t k = 0; k < a.bezier().size(); ++k) {
                const CubicBezier& z = a.bezier()[k];
                const CubicBezier mapped{map(z.p0), map(z.c1), map(z.c2), map(z.p3)};
                QVERIFY(largestGap(mapped, b.bezier()[k]) <= tolerance);
            }
        }
    }

    void aGivenDirectionIsKeptAndATensionPullsTheHandlesIn()
    {
        CurveSpec spec = hobby({Vec3(0, 0, 0), Vec3(10, 8, 0), Vec3(20, 0, 0), Vec3(30, 6, 0)}, false);
        spec.tangents.assign(4, Vec3::Zero());
        spec.tangents[1] = Vec3(1, -0.5, 0);
        const PiecewiseCurve given = buildOrFail(spec);
        const Vec3 leaving = given.derivative(1, 0.0), arriving = given.derivative(0, 1.0);
        const Vec3 want = spec.tangents[1].normalized();
        QVERIFY(std::abs(leaving.normalized().cross(want).z()) <= 1e-14 && leaving.dot(want) > 0);
        QVERIFY(std::abs(arriving.normalized().cross(want).z()) <= 1e-14 && arriving.dot(want) > 0);
        // the solution shows it too: θ_1 is the direction's angle from chord 1
        const HobbySolution s = solveHobby(spec);
        QCOMPARE(s.rows[1].condition, HobbyRow::Condition::GivenDirection);
        QVERIFY(std::abs(s.theta[1] - (std::atan2(-0.5, 1.0) - std::atan2(-8.0, 10.0))) <= 1e-15);
        // a tension at point 2 shortens both handles there
        CurveSpec tight = spec;
        tight.tangents.clear();
        CurveSpec loose = tight;
        tight.tensions = {1, 1, 3, 1};
        const PiecewiseCurve a = buildOrFail(loose), b = buildOrFail(tight);
        // (a third, as the velocity divides by it, but the angles change a little too)
        QVERIFY((b.bezier()[1].c2 - b.bezier()[1].p3).norm() < 0.7 * (a.bezier()[1].c2 - a.bezier()[1].p3).norm());
        QVERIFY((b.bezier()[2].c1 - b.bezier()[2].p0).norm() < 0.7 * (a.bezier()[2].c1 - a.bezier()[2].p0).norm());
    }

    void theInteriorRowsAreMetaPostsEquation()
    {
        // all tensions 1: θ_{k-1}/d_{k-1} + 2(1/d_{k-1} + 1/d_k) θ_k + θ_{k+1}/d_k = -2ψ_k/d_{k-1} - ψ_{k+1}/d_k
        std::mt19937_64 rng(3);
        const CurveSpec spec = hobby(curves::test::randomPath(rng, 7, 2), false);
        const HobbySolution s = solveHobby(spec);
        for (std::size_t k = 1; k + 1 < 7; ++k) {
            const HobbyRow& r = s.rows[k];
            const double a = s.chord[k - 1], b = s.chord[k];
            QVERIFY(std::abs(r.sub - 1 / a) <= 1e-15 / a && std::abs(r.sup - 1 / b) <= 1e-15 / b);
            QVERIFY(std::abs(r.diag - 2 * (1 / a + 1 / b)) <= 1e-14 * r.diag);
            QVERIFY(std::abs(r.rhs - (-2 * s.psi[k] / a - s.psi[k + 1] / b)) <= 1e-14 * (1 / a + 1 / b));
            // and the solution satisfies it
            QVERIFY(std::abs(r.sub * s.theta[k - 1] + r.diag * s.theta[k] + r.sup * s.theta[k + 1] - r.rhs) <= 1e-13 * r.diag);
        }
    }

    // The Equations panel's form of it: the same rows, densely; solved, the same angles.
    void theDenseSystemGivesTheSameAngles()
    {
        std::mt19937_64 rng(9);
        for (bool closed : {false, true}) {
            CurveSpec spec = hobby(curves::test::randomPath(rng, 9, 2), closed);
            spec.tangents.assign(9, Vec3::Zero());
            spec.tangents[4] = Vec3(1, 2, 0);
            spec.start.curl = 0.5;
            const auto system = chapterSystem(spec, SystemForm::HobbyAngles);
            QVERIFY(system);
            QCOMPARE(chapterForms(CurveKind::Hobby), std::vector<SystemForm>{SystemForm::HobbyAngles});
            const Eigen::MatrixXd theta = solveDense(*system);
            const HobbySolution s = solveHobby(spec);
            for (int k = 0; k < 9; ++k)
                QVERIFY(std::abs(theta(k, 0) - s.theta[std::size_t(k)]) <= 1e-12);
            QCOMPARE(QString::fromStdString(system->rowLabels[4]), QStringLiteral("direction at p4"));
            QCOMPARE(QString::fromStdString(system->rowLabels[3]), QStringLiteral("mock curvature at p3"));
            QCOMPARE(QString::fromStdString(system->rowLabels[0]), closed ? QStringLiteral("mock curvature at p0") : QStringLiteral("curl 0.5 at p0"));
        }
    }

    void badValuesAreNamed()
    {
        CurveSpec spec = hobby({Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 0, 0)}, false);
        spec.tensions = {1, 0.5, 1};
        auto e = validate(spec);
        QVERIFY(e);
        QCOMPARE(QString::fromStdString(e->field), QStringLiteral("tensions[1]"));
        QCOMPARE(QString::fromStdString(e->message), QStringLiteral("must be between 0.75 and 10000, got 0.5"));
        spec.tensions = {1, 1};
        QCOMPARE(QString::fromStdString(validate(spec)->field), QStringLiteral("tensions"));
        spec.tensions.clear();
        spec.start.curl = -1;
        QCOMPARE(QString::fromStdString(validate(spec)->field), QStringLiteral("start.curl"));
        spec.start.curl = 1;
        spec.points[1] = spec.points[0];
        e = validate(spec);
        QCOMPARE(QString::fromStdString(e->field), QStringLiteral("points[1]"));
        QVERIFY(QString::fromStdString(e->message).contains(QStringLiteral("Hobby spline needs a non-zero distance")));
        spec.points[1] = Vec3(1, 1, 0);
        spec.dimension = 3;
        QCOMPARE(QString::fromStdString(validate(spec)->field), QStringLiteral("dimension"));
        spec.dimension = 2;
        spec.tangents = {Vec3::Zero(), Vec3(1, std::nan(""), 0), Vec3::Zero()};
        QCOMPARE(QString::fromStdString(validate(spec)->field), QStringLiteral("directions[1]"));
        spec.tangents.clear();
        QVERIFY(!validate(spec));
    }
};

QTEST_MAIN(HobbySplines)
#include "tst_hobby.moc"
