// The windowed re-solve of global splines (engine/global_window.h): after random moves of one to
// three points of random natural (open and closed, every parameterization, natural and clamped
// ends) and function splines, rebuild() gives every control point within 1e-12 of the curve's
// extent (its control points' box) of what a full build() gives, also after many moves in a row (no drift) and with knot
// intervals spread over twelve orders of magnitude; it re-solves a window, not the curve, once
// the curve is long enough; the segments it reports cover every segment that changed.

#include "engine/global_window.h"
#include "engine/validate.h"
#include "support/engine_support.h"

#include <QString>

using namespace curves::engine;
using curves::test::buildOrFail;

namespace {

// The size of a curve: the diagonal of its control points' box (a natural spline over wildly
// uneven knots swings far beyond its points, and its control points round at that scale).
double extent(const PiecewiseCurve& curve)
{
    Vec3 low = curve.bezier().front().p0, high = low;
    for (const CubicBezier& z : curve.bezier())
        for (const Vec3& p : {z.p0, z.c1, z.c2, z.p3}) {
            low = low.cwiseMin(p);
            high = high.cwiseMax(p);
        }
    return (high - low).norm();
}

double largestDifference(const PiecewiseCurve& a, const PiecewiseCurve& b)
{
    double worst = 0.0;
    for (std::size_t s = 0; s < a.bezier().size(); ++s) {
        const CubicBezier& x = a.bezier()[s];
        const CubicBezier& y = b.bezier()[s];
        for (const Vec3& d : {Vec3(x.p0 - y.p0), Vec3(x.c1 - y.c1), Vec3(x.c2 - y.c2), Vec3(x.p3 - y.p3)})
            worst = std::max(worst, d.cwiseAbs().maxCoeff());
    }
    return worst;
}

bool inRange(const SegmentRange& r, int segment, int segments)
{
    for (int k = 0; k < r.count; ++k)
        if ((r.first + k) % segments == segment)
            return true;
    return false;
}

// A random walk of n points (steps of 0.1 to 10 units, or over 1e-6..1e6 when `spread`).
CurveSpec walk(std::mt19937_64& rng, CurveKind kind, bool closed, int n, bool spread)
{
    std::uniform_real_distribution<double> angle(-3.14159, 3.14159), unit(0.0, 1.0);
    CurveSpec spec;
    spec.kind = kind;
    spec.closed = closed;
    Vec3 p = Vec3::Zero();
    for (int i = 0; i < n; ++i) {
        spec.points.push_back(p);
        const double step = spread ? std::pow(10.0, -6.0 + 12.0 * unit(rng)) : 0.1 + 9.9 * unit(rng);
        const double a = angle(rng);
        p += kind == CurveKind::Function ? Vec3(step, step * std::sin(a), 0.0) : Vec3(step * std::cos(a), step * std::sin(a), 0.0);
    }
    return spec;
}

}  // namespace

class GlobalWindow final : public QObject {
    Q_OBJECT
private slots:
    void movesMatchTheFullSolve()
    {
        std::mt19937_64 rng(14);
        int windowed = 0, cases = 0;
        for (CurveKind kind : {CurveKind::Natural, CurveKind::Function})
            for (bool closed : {false, true})
                for (Parameterization param : allParameterizations)
                    for (bool clamped : {false, true})
                        for (bool spread : {false, true}) {
                            if (kind == CurveKind::Function && (closed || param != Parameterization::Uniform))
                                continue;  // a graph is open; its knots are its x
                            const int n = std::uniform_int_distribution<int>(3, 900)(rng);
                            CurveSpec spec = walk(rng, kind, closed, n, spread);
                            spec.parameterization = param;
                            if (clamped) {
                                spec.start = {EndCondition::Type::Clamped, Vec3(1.5, -2.0, 0.0), 0.7};
                                spec.end = {EndCondition::Type::Clamped, Vec3(-3.0, 0.5, 0.0), -1.2};
                            }
                            PiecewiseCurve curve = PiecewiseCurve::preparedForEdits(buildOrFail(spec), spec);
                            const double size = extent(curve);
                            for (int move = 0; move < 60; ++move, ++cases) {
                                const int first = std::uniform_int_distribution<int>(0, n - 1)(rng);
                                const int last = std::min(n - 1, first + int(rng() % 3));
                                const double reach = size * std::pow(10.0, -double(rng() % 6));  // 1 to 1e-5 of the size
                                std::uniform_real_distribution<double> u(-reach, reach);
                                CurveSpec moved = spec;
                                for (int i = first; i <= last; ++i) {
                                    Vec3& p = moved.points[std::size_t(i)];
                                    if (kind == CurveKind::Function)
                                        p.y() += u(rng);  // x stays between its neighbours
                                    else
                                        p += Vec3(u(rng), u(rng), 0.0);
                                }
                                if (validatePoints(moved, first, last))
                                    continue;  // two chordal points met
                                spec = moved;
                                const PiecewiseCurve before = curve;
                                Rebuilt r = PiecewiseCurve::rebuild(std::move(curve), spec, first, last);
                                QVERIFY(std::holds_alternative<PiecewiseCurve>(r.curve));
                                curve = std::get<PiecewiseCurve>(std::move(r.curve));
                                const PiecewiseCurve full = buildOrFail(spec);
                                QCOMPARE(curve.segmentCount(), full.segmentCount());
                                const double error = largestDifference(curve, full) / extent(full);
                                QVERIFY2(error <= 1e-12, qPrintable(QStringLiteral("%1 %2 n=%3: %4 of the extent off after move %5")
                                                                        .arg(kindName(kind).data()).arg(closed ? "closed" : "open").arg(n).arg(error).arg(move)));
                                windowed += r.resolved.count < curve.segmentCount() ? 1 : 0;
                                for (int s = 0; s < curve.segmentCount(); ++s)  // what changed was reported
                                    if (!(before.bezier()[std::size_t(s)] == curve.bezier()[std::size_t(s)]))
                                        QVERIFY(inRange(r.resolved, s, curve.segmentCount()));
                            }
                        }
        QVERIFY2(windowed > cases / 2, qPrintable(QStringLiteral("only %1 of %2 moves were windowed").arg(windowed).arg(cases)));
    }

    void aLongCurveReSolvesOnlyAWindow()
    {
        std::mt19937_64 rng(15);
        CurveSpec spec = walk(rng, CurveKind::Natural, false, 100000, false);
        spec.parameterization = Parameterization::Chordal;
        const PiecewiseCurve built = buildOrFail(spec);
        PiecewiseCurve curve = PiecewiseCurve::preparedForEdits(built, spec);
        QVERIFY(curve.bezier() == built.bezier());  // prepared, not changed
        spec.points[50000] += Vec3(2.0, -1.0, 0.0);
        Rebuilt r = PiecewiseCurve::rebuild(std::move(curve), spec, 50000, 50000);
        QVERIFY(std::holds_alternative<PiecewiseCurve>(r.curve));
        QVERIFY2(r.resolved.count < 200, qPrintable(QString::number(r.resolved.count)));
        QVERIFY(r.resolved.first < 50000 && r.resolved.first + r.resolved.count > 50000);
        const PiecewiseCurve full = buildOrFail(spec);
        QVERIFY(largestDifference(std::get<PiecewiseCurve>(r.curve), full) <= 1e-12 * extent(full));
        // unprepared, the first move solves the curve whole and keeps its tangents for the next
        spec.points[70000] += Vec3(-1.0, 0.5, 0.0);
        Rebuilt whole = PiecewiseCurve::rebuild(buildOrFail(spec), spec, 70000, 70000);
        QCOMPARE(whole.resolved.count, 99999);
        spec.points[70000] += Vec3(-1.0, 0.5, 0.0);
        const Rebuilt next = PiecewiseCurve::rebuild(std::get<PiecewiseCurve>(std::move(whole.curve)), spec, 70000, 70000);
        QVERIFY(next.resolved.count < 200);
    }

    void aShortClosedCurveIsSolvedWhole()
    {
        std::mt19937_64 rng(16);
        CurveSpec spec = walk(rng, CurveKind::Natural, true, 30, false);
        PiecewiseCurve curve = buildOrFail(spec);
        spec.points[4] += Vec3(1.0, 1.0, 0.0);
        const Rebuilt r = PiecewiseCurve::rebuild(curve, spec, 4, 4);
        QCOMPARE(r.resolved, (SegmentRange{0, 30}));
        QVERIFY(std::get<PiecewiseCurve>(r.curve).bezier() == buildOrFail(spec).bezier());
    }

    void anInvalidMoveIsRefusedWithTheValidationMessage()
    {
        std::mt19937_64 rng(17);
        CurveSpec spec = walk(rng, CurveKind::Function, false, 400, false);
        const PiecewiseCurve curve = buildOrFail(spec);
        spec.points[200].x() = spec.points[198].x();  // x no longer increases
        const Rebuilt r = PiecewiseCurve::rebuild(curve, spec, 200, 200);
        QVERIFY(std::holds_alternative<SpecError>(r.curve));
        QCOMPARE(std::get<SpecError>(r.curve), *validate(spec));
    }
};

QTEST_APPLESS_MAIN(GlobalWindow)
#include "tst_global_window.moc"
