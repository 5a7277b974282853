// Every degenerate or bad input gives its documented message (docs/engine.md, "Validation"),
// build() refuses it with the same message, and no refused spec ever yields a curve. Degenerate
// but legal inputs (duplicate points with uniform knots, two points) build finite curves.

#include "engine/validate.h"
#include "support/engine_support.h"

#include <limits>

using namespace curves::engine;

namespace {

CurveSpec line(CurveKind kind, int n)
{
    CurveSpec spec;
    spec.kind = kind;
    for (int i = 0; i < n; ++i)
        spec.points.push_back(Vec3(i, (i * i) % 3, 0));
    if (kind == CurveKind::Hermite)
        spec.tangents.assign(std::size_t(n), Vec3(1, 0, 0));
    return spec;
}

constexpr double notANumber = std::numeric_limits<double>::quiet_NaN();
constexpr double inf = std::numeric_limits<double>::infinity();

}  // namespace

class Validation final : public QObject {
    Q_OBJECT
private slots:
    void badInputGivesItsMessage_data()
    {
        QTest::addColumn<int>("dummy");  // specs are built in the test body by row name
        QTest::addColumn<QString>("expected");
        auto row = [](const char* name, const char* message) { QTest::newRow(name) << 0 << QString::fromUtf8(message); };
        row("too few natural", "points: an open natural cubic spline needs at least 2 points, got 1");
        row("too few closed catmull-rom", "points: a closed Catmull-Rom spline needs at least 3 points, got 2");
        row("too few open bspline", "points: an open B-spline needs at least 4 points, got 3");
        row("too few closed bspline", "points: a closed B-spline needs at least 3 points, got 2");
        row("bezier not 3k+1", "points: an open Bézier curve needs 3k+1 points (4, 7, 10, ...): anchor, control, control, anchor, ...; got 5");
        row("closed bezier not 3k", "points: a closed Bézier curve needs 3k points (3, 6, 9, ...): anchor, control, control, anchor, ...; got 7");
        row("empty", "points: an open Hermite spline needs at least 2 points, got 0");
        row("nan coordinate", "points[2]: y is not a finite number (nan)");
        row("infinite coordinate", "points[0]: x is not a finite number (-inf)");
        row("z in 2-D", "points[1]: z must be 0 in a 2-D curve, got 5");
        row("x repeats in function", "points[3]: x must increase (x[2] = 2, x[3] = 2)");
        row("x decreases in polynomial", "points[1]: x must increase (x[0] = 0, x[1] = -1)");
        row("closed function", "closed: a function spline is a graph y(x) and cannot be closed");
        row("3-D polynomial", "dimension: an interpolating polynomial is a graph y(x) in the plane and cannot be 3-D");
        row("bad dimension", "dimension: must be 2 or 3, got 4");
        row("too many polynomial points", "points: a single interpolating polynomial is limited to 100 points (degree 99), got 101; use a function spline for more");
        row("duplicate chordal", "points[2]: points[1] and points[2] coincide: a chordal parameterization needs a non-zero distance between neighbours (move one, or use uniform knots)");
        row("duplicate centripetal catmull-rom", "points[1]: points[0] and points[1] coincide: a centripetal parameterization needs a non-zero distance between neighbours (move one, or use uniform knots)");
        row("closed last equals first", "points[3]: the last point coincides with the first (points[0]); a closed curve joins them itself, so remove the duplicate or use uniform knots");
        row("tangent count", "tangents: a Hermite spline needs one tangent per point (4 points), got 3");
        row("nan tangent", "tangents[1]: x is not a finite number (nan)");
        row("tension out of range", "tension: must be between -1 and 1, got 1.5");
        row("nan tension", "tension: must be between -1 and 1, got nan");
        row("nan slope", "start.slope: the slope dy/dx is not a finite number (nan)");
        row("infinite end derivative", "end.slope: y is not a finite number (inf)");
    }

    void badInputGivesItsMessage()
    {
        QFETCH(QString, expected);
        const QByteArray name = QTest::currentDataTag();
        CurveSpec spec = line(CurveKind::Natural, 4);
        if (name == "too few natural") spec = line(CurveKind::Natural, 1);
        if (name == "too few closed catmull-rom") { spec = line(CurveKind::CatmullRom, 2); spec.closed = true; }
        if (name == "too few open bspline") spec = line(CurveKind::BSpline, 3);
        if (name == "too few closed bspline") { spec = line(CurveKind::BSpline, 2); spec.closed = true; }
        if (name == "bezier not 3k+1") spec = line(CurveKind::Bezier, 5);
        if (name == "closed bezier not 3k") { spec = line(CurveKind::Bezier, 7); spec.closed = true; }
        if (name == "empty") spec = line(CurveKind::Hermite, 0);
        if (name == "nan coordinate") spec.points[2].y() = notANumber;
        if (name == "infinite coordinate") spec.points[0].x() = -inf;
        if (name == "z in 2-D") spec.points[1].z() = 5;
        if (name == "x repeats in function") { spec = line(CurveKind::Function, 5); spec.points[3].x() = 2; }
        if (name == "x decreases in polynomial") { spec = line(CurveKind::Polynomial, 3); spec.points[1].x() = -1; }
        if (name == "closed function") { spec = line(CurveKind::Function, 4); spec.closed = true; }
        if (name == "3-D polynomial") { spec = line(CurveKind::Polynomial, 4); spec.dimension = 3; }
        if (name == "bad dimension") spec.dimension = 4;
        if (name == "too many polynomial points") spec = line(CurveKind::Polynomial, 101);
        if (name == "duplicate chordal") { spec.parameterization = Parameterization::Chordal; spec.points[2] = spec.points[1]; }
        if (name == "duplicate centripetal catmull-rom") {
            spec = line(CurveKind::CatmullRom, 4);
            spec.parameterization = Parameterization::Centripetal;
            spec.points[1] = spec.points[0];
        }
        if (name == "closed last equals first") {
            spec.closed = true;
            spec.parameterization = Parameterization::Chordal;
            spec.points[3] = spec.points[0];
        }
        if (name == "tangent count") { spec = line(CurveKind::Hermite, 4); spec.tangents.pop_back(); }
        if (name == "nan tangent") { spec = line(CurveKind::Hermite, 4); spec.tangents[1].x() = notANumber; }
        if (name == "tension out of range") { spec.kind = CurveKind::Cardinal; spec.tension = 1.5; }
        if (name == "nan tension") { spec.kind = CurveKind::Cardinal; spec.tension = notANumber; }
        if (name == "nan slope") { spec = line(CurveKind::Function, 4); spec.start = {EndCondition::Type::Clamped, Vec3::Zero(), notANumber}; }
        if (name == "infinite end derivative") spec.end = {EndCondition::Type::Clamped, Vec3(0, inf, 0), 0};

        const auto error = validate(spec);
        QVERIFY2(error, "expected an error");
        QCOMPARE(QString::fromStdString(error->describe()), expected);
        const BuildResult built = PiecewiseCurve::build(spec);
        QVERIFY(std::holds_alternative<SpecError>(built));
        QCOMPARE(std::get<SpecError>(built), *error);
    }

    void errorsNameThePointIndex()
    {
        CurveSpec spec = line(CurveKind::Natural, 6);
        spec.points[4].x() = notANumber;
        const auto error = validate(spec);
        QVERIFY(error);
        QCOMPARE(error->index, 4);
        QCOMPARE(error->field, std::string("points[4]"));
    }

    void duplicatePointsAreLegalWithUniformKnots()
    {
        for (CurveKind kind : {CurveKind::Natural, CurveKind::CatmullRom, CurveKind::Cardinal, CurveKind::Hermite,
                               CurveKind::BSpline}) {
            for (bool closed : {false, true}) {
                CurveSpec spec = line(kind, 5);
                spec.closed = closed;
                spec.points[2] = spec.points[1];
                if (closed)
                    spec.points[4] = spec.points[0];
                const PiecewiseCurve curve = curves::test::buildOrFail(spec);
                for (int s = 0; s < curve.segmentCount(); ++s)
                    for (double t : {0.0, 0.5, 1.0})
                        QVERIFY(curve.point(s, t).allFinite());
            }
        }
    }

    void validatePointsChecksOnlyTheMovedRange()
    {
        CurveSpec spec = line(CurveKind::CatmullRom, 6);
        spec.parameterization = Parameterization::Chordal;
        QVERIFY(!validatePoints(spec, 0, 5));
        spec.points[3] = spec.points[4];  // chord 3-4 now has length zero
        QVERIFY(validatePoints(spec, 3, 3));
        QVERIFY(validatePoints(spec, 4, 4));
        QVERIFY(!validatePoints(spec, 0, 1));  // far away: not looked at
        spec.closed = true;
        spec.points[3] = Vec3(3, 9, 0);
        spec.points[5] = spec.points[0];  // the closing chord
        QVERIFY(validatePoints(spec, 0, 0));
        QVERIFY(validatePoints(spec, 5, 5));
    }

    void overflowingSolutionsAreRefusedNotReturned()
    {
        CurveSpec spec = line(CurveKind::Cardinal, 4);
        spec.points[3] = Vec3(1e308, -1e308, 0);
        spec.points[0] = Vec3(-1e308, 1e308, 0);
        const BuildResult built = PiecewiseCurve::build(spec);
        QVERIFY(std::holds_alternative<SpecError>(built));
        QVERIFY(std::get<SpecError>(built).message.find("overflow") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(Validation)
#include "tst_validation.moc"
