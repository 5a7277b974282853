// Split and join: wherever the split says it is exact, the parts trace the original curve and
// nothing else (every sample of each lies on the other), for every kind, open and closed, 2-D and
// 3-D; B-splines stay B-splines at a joint; a Bézier split and joined again is the original.

#include "engine/analysis.h"
#include "engine/split_join.h"
#include "support/engine_support.h"

#include <QTest>

#include <random>

using namespace curves::engine;
using curves::test::buildOrFail;
using curves::test::randomSpec;
using Fidelity = SplitResult::Fidelity;

namespace {

std::vector<Vec3> samples(const PiecewiseCurve& curve)
{
    std::vector<Vec3> out;
    for (int s = 0; s < curve.segmentCount(); ++s)
        for (double t : {0.0, 0.21, 0.5, 0.83})
            out.push_back(curve.point(s, t));
    if (curve.segmentCount() > 0)
        out.push_back(curve.point(curve.segmentCount() - 1, 1.0));
    return out;
}

// The farthest any sample of `from` lies from `to`.
double farthest(const PiecewiseCurve& from, const std::vector<PiecewiseCurve>& to)
{
    double worst = 0.0;
    for (const Vec3& p : samples(from)) {
        double best = 1e300;
        for (const PiecewiseCurve& c : to)
            if (const auto near = nearestPoint(c, p))
                best = std::min(best, near->distance);
        worst = std::max(worst, best);
    }
    return worst;
}

void checkTracesOriginal(const PiecewiseCurve& original, const SplitResult& split, const QByteArray& where)
{
    std::vector<PiecewiseCurve> parts;
    for (const CurveSpec& p : split.parts)
        parts.push_back(buildOrFail(p));
    QVERIFY2(farthest(original, parts) < 1e-9, where + ": the parts leave out some of the curve");
    for (const PiecewiseCurve& p : parts)
        QVERIFY2(farthest(p, {original}) < 1e-9, where + ": a part leaves the curve");
}

}  // namespace

class SplitJoinTest final : public QObject {
    Q_OBJECT

private slots:
    void splitAtEveryPoint()
    {
        std::mt19937_64 rng(41);
        int exact = 0, reshaped = 0;
        for (CurveKind kind : allCurveKinds)
            for (bool closed : {false, true})
                for (int dimension : {2, 3}) {
                    if (closed && isGraphKind(kind))
                        continue;
                    CurveSpec spec = randomSpec(rng, kind, closed, 10, dimension);
                    if (kind == CurveKind::Natural)
                        spec.parameterization = dimension == 3 ? Parameterization::Chordal : Parameterization::Centripetal;
                    const PiecewiseCurve curve = buildOrFail(spec);
                    for (int i = 0; i < int(spec.points.size()); ++i) {
                        const QByteArray where = QByteArray(kindName(kind).data()) + (closed ? " closed " : " open ") +
                                                 QByteArray::number(dimension) + "-D at point " + QByteArray::number(i);
                        const auto split = splitAtPoint(spec, curve, i);
                        const bool endOfOpen = !closed && (i == 0 || i == int(spec.points.size()) - 1);
                        const bool handle = kind == CurveKind::Bezier && i % 3 != 0;
                        if (kind == CurveKind::BSpline && endOfOpen) {
                            QVERIFY2(split, where);  // the nearest inner joint
                        } else if (endOfOpen || handle) {
                            QVERIFY2(!split, where + ": an end or a handle cannot cut the curve");
                            continue;
                        }
                        QVERIFY2(split, where);
                        QCOMPARE(int(split->parts.size()), closed ? 1 : 2);
                        for (const CurveSpec& p : split->parts)
                            QVERIFY2(p.kind == kind && !p.closed, where);
                        if (split->fidelity == Fidelity::Exact) {
                            checkTracesOriginal(curve, *split, where);
                            ++exact;
                        } else {
                            QVERIFY2(kind == CurveKind::CatmullRom || kind == CurveKind::Cardinal || kind == CurveKind::Polynomial, where);
                            ++reshaped;
                        }
                    }
                }
        QVERIFY(exact > 50 && reshaped > 10);
    }

    void splitAtPlaces()
    {
        std::mt19937_64 rng(42);
        for (bool closed : {false, true}) {
            // Bézier: exact anywhere, the kind kept
            const CurveSpec bezier = randomSpec(rng, CurveKind::Bezier, closed, 10, 3);
            const PiecewiseCurve bc = buildOrFail(bezier);
            auto split = splitAtPlace(bezier, bc, 1, 0.37);
            QVERIFY(split && split->fidelity == Fidelity::Exact && split->parts.front().kind == CurveKind::Bezier);
            checkTracesOriginal(bc, *split, "bezier mid-segment");
            // B-spline: at a joint a B-spline again, mid-span exact as Bézier
            const CurveSpec bspline = randomSpec(rng, CurveKind::BSpline, closed, 9, 2);
            const PiecewiseCurve sc = buildOrFail(bspline);
            split = splitAtPlace(bspline, sc, 2, 1.0);
            QVERIFY(split && split->fidelity == Fidelity::Exact && split->parts.front().kind == CurveKind::BSpline);
            checkTracesOriginal(sc, *split, "bspline at a joint");
            split = splitAtPlace(bspline, sc, 2, 0.6);
            QVERIFY(split && split->fidelity == Fidelity::ExactAsBezier && split->parts.front().kind == CurveKind::Bezier);
            checkTracesOriginal(sc, *split, "bspline mid-span");
            // an interpolating kind gets a point there and is cut at it
            const CurveSpec natural = randomSpec(rng, CurveKind::Natural, closed, 6, 2);
            const PiecewiseCurve nc = buildOrFail(natural);
            split = splitAtPlace(natural, nc, 1, 0.5);
            QVERIFY(split && split->fidelity == Fidelity::EndsReshaped);
            const Vec3 cut = nc.point(1, 0.5);
            QVERIFY((split->parts.front().points.back() - cut).norm() < 1e-12);
        }
    }

    void bsplinePartsHaveClampedUniformKnots()
    {
        std::mt19937_64 rng(43);
        const CurveSpec spec = randomSpec(rng, CurveKind::BSpline, false, 9, 2);  // 6 segments
        const PiecewiseCurve curve = buildOrFail(spec);
        // the whole curve between its first and last joint is the curve itself
        const std::vector<Vec3> same = bsplineBetweenJoints(curve, 0, curve.segmentCount());
        QCOMPARE(same.size(), spec.points.size());
        for (std::size_t i = 0; i < same.size(); ++i)
            QVERIFY((same[i] - spec.points[i]).norm() < 1e-12);
        const auto split = splitAtPoint(spec, curve, 4);  // joint 3
        QVERIFY(split);
        QCOMPARE(split->parts[0].points.size(), std::size_t(6));
        QCOMPARE(split->parts[1].points.size(), std::size_t(6));
        QVERIFY((split->parts[0].points.back() - curve.point(3, 0.0)).norm() < 1e-12);
    }

    void joinIsTheInverseOfSplit()
    {
        std::mt19937_64 rng(44);
        const CurveSpec spec = randomSpec(rng, CurveKind::Bezier, false, 13, 2);
        const auto split = splitAtPoint(spec, buildOrFail(spec), 6);
        QVERIFY(split);
        const auto back = joined(split->parts[0], split->parts[1]);
        QVERIFY(back);
        QCOMPARE(*back, spec);
        const CurveSpec hermite = randomSpec(rng, CurveKind::Hermite, false, 7, 3);
        const auto cut = splitAtPoint(hermite, buildOrFail(hermite), 3);
        QVERIFY(cut);
        QCOMPARE(*joined(cut->parts[0], cut->parts[1]), hermite);
    }

    void joinMergesTheEnds()
    {
        CurveSpec a, b;
        a.kind = b.kind = CurveKind::Bezier;
        a.points = {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 1, 0), Vec3(3, 0, 0)};
        b.points = {Vec3(5, 0, 0), Vec3(6, -1, 0), Vec3(7, -1, 0), Vec3(8, 0, 0)};
        const auto j = joined(a, b);
        QVERIFY(j);
        QCOMPARE(j->points.size(), std::size_t(7));
        QCOMPARE(j->points[3], Vec3(4, 0, 0));  // the midpoint
        QCOMPARE(j->points[2], Vec3(3, 1, 0));  // the handles moved with their anchors
        QCOMPARE(j->points[4], Vec3(5, -1, 0));
        std::string why;
        b.kind = CurveKind::Natural;
        QVERIFY(!joined(a, b, &why));
        QVERIFY(why.find("different kinds") != std::string::npos);
        b.kind = CurveKind::Bezier;
        b.closed = true;
        QVERIFY(!joined(a, b, &why));
        QVERIFY(why.find("closed") != std::string::npos);
    }
};

QTEST_APPLESS_MAIN(SplitJoinTest)
#include "tst_split_join.moc"
