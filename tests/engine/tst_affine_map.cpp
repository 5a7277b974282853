// Transforms of whole curves: wherever mapFit() says Exact, the curve solved from the mapped spec
// is the mapped curve, for every kind, open and closed, 2-D and 3-D, with clamped ends; where it
// says Reshapes the curve really does change (so the rule is needed), and Breaks is said only for
// graphs whose x stop increasing.

#include "engine/affine_map.h"
#include "engine/analysis.h"
#include "support/engine_support.h"

#include <QTest>

#include <numbers>
#include <random>

using namespace curves::engine;
using curves::test::buildOrFail;
using curves::test::randomSpec;

namespace {

constexpr double pi = std::numbers::pi;

struct NamedMap {
    const char* name;
    AffineMap map;
};

std::vector<NamedMap> maps()
{
    AffineMap shear;
    shear.linear(0, 1) = 0.7;
    AffineMap graphShear;  // y' = y + 0.5 x keeps graphs graphs
    graphShear.linear(1, 0) = 0.5;
    return {
        {"translation", translation(Vec3(3.5, -2.25, 1.0))},
        {"rotation 30° about (1, 2)", rotation(pi / 6, Vec3(1, 2, 0))},
        {"rotation 90°", rotation(pi / 2, Vec3(0, 0, 0))},
        {"rotation about x", rotation(0.4, Vec3(1, 0, 0), Vec3(1, 0, 0))},
        {"uniform scale 2.5", scaling(Vec3(2.5, 2.5, 2.5), Vec3(1, 1, 0))},
        {"scale 2 × 0.5", scaling(Vec3(2, 0.5, 1), Vec3(0, 0, 0))},
        {"scale y by -1", scaling(Vec3(1, -1, 1), Vec3(0, 3, 0))},
        {"mirror in x = 4", mirror(Vec3(4, 0, 0), Vec3(4, 1, 0))},
        {"mirror in a slant line", mirror(Vec3(0, 0, 0), Vec3(1, 2, 0))},
        {"shear x += 0.7 y", shear},
        {"graph shear y += 0.5 x", graphShear},
    };
}

// The largest distance from a sample of `original` mapped by `map` to the curve `mapped`.
double distanceFromMapped(const PiecewiseCurve& original, const AffineMap& map, const PiecewiseCurve& mapped)
{
    double worst = 0.0;
    for (int s = 0; s < original.segmentCount(); ++s)
        for (double t : {0.0, 0.13, 0.5, 0.77, 1.0}) {
            const Vec3 target = map(original.point(s, t));
            const auto near = nearestPoint(mapped, target);
            worst = std::max(worst, near ? (near->point - target).norm() : 1e300);
        }
    return worst;
}

CurveSpec withClampedEnds(CurveSpec spec)
{
    using Type = EndCondition::Type;
    spec.start = {Type::Clamped, Vec3(1, 2, spec.dimension == 3 ? 0.5 : 0.0), 0.75};
    spec.end = {Type::Clamped, Vec3(-2, 1, 0), -0.3};
    return spec;
}

}  // namespace

class AffineMapTest final : public QObject {
    Q_OBJECT

private slots:
    void exactWhereTheKindIsInvariant()
    {
        std::mt19937_64 rng(31);
        int exact = 0, reshaped = 0, broken = 0;
        for (CurveKind kind : allCurveKinds)
            for (Parameterization param : allParameterizations)
                for (bool closed : {false, true})
                    for (int dimension : {2, 3})
                        for (bool clamped : {false, true}) {
                            if ((!usesParameterization(kind) && param != Parameterization::Uniform) ||
                                (closed && isGraphKind(kind)) || (clamped && !usesEndConditions(kind)))
                                continue;
                            CurveSpec spec = randomSpec(rng, kind, closed, 8, dimension);
                            spec.parameterization = param;
                            if (clamped)
                                spec = withClampedEnds(spec);
                            const PiecewiseCurve original = buildOrFail(spec);
                            for (const NamedMap& m : maps()) {
                                const MapFit fit = mapFit(spec, m.map);
                                const QByteArray where = QByteArray(kindName(kind).data()) + " " +
                                                         parameterizationName(param).data() + (closed ? " closed " : " open ") +
                                                         QByteArray::number(dimension) + "-D" + (clamped ? " clamped, " : ", ") + m.name;
                                if (fit == MapFit::Breaks) {
                                    QVERIFY2(isGraphKind(kind), where);
                                    ++broken;
                                    continue;
                                }
                                const AffineMap seen = spec.dimension == 2 ? planePart(m.map) : m.map;
                                const PiecewiseCurve mapped = buildOrFail(mappedSpec(spec, m.map));
                                const double gap = distanceFromMapped(original, seen, mapped);
                                if (fit == MapFit::Exact) {
                                    QVERIFY2(gap < 1e-9, where + ": off by " + QByteArray::number(gap));
                                    ++exact;
                                } else {
                                    QVERIFY2(gap > 1e-6, where + ": said to reshape, but the curve is the same");
                                    ++reshaped;
                                }
                            }
                        }
        // every outcome was met
        QVERIFY(exact > 100 && reshaped > 5 && broken > 2);
    }

    void rulesNamedByTheKind()
    {
        std::mt19937_64 rng(32);
        const AffineMap stretch = scaling(Vec3(2, 1, 1), Vec3::Zero());
        CurveSpec chordal = randomSpec(rng, CurveKind::CatmullRom, false, 6, 2);
        chordal.parameterization = Parameterization::Chordal;
        QCOMPARE(mapFit(chordal, stretch), MapFit::Reshapes);
        QCOMPARE(mapFit(chordal, rotation(1.0, Vec3(3, 4, 0))), MapFit::Exact);
        chordal.parameterization = Parameterization::Uniform;
        QCOMPARE(mapFit(chordal, stretch), MapFit::Exact);
        // a 2-D curve does not care how z would scale
        CurveSpec plane = randomSpec(rng, CurveKind::Natural, false, 6, 2);
        plane.parameterization = Parameterization::Centripetal;
        QCOMPARE(mapFit(plane, scaling(Vec3(3, 3, 1), Vec3::Zero())), MapFit::Exact);
        CurveSpec graph;  // y rises and falls: turned a quarter, its x would too
        graph.kind = CurveKind::Function;
        graph.points = {Vec3(0, 0, 0), Vec3(1, 2, 0), Vec3(2, 1, 0), Vec3(3, 3, 0)};
        QCOMPARE(mapFit(graph, rotation(pi / 2, Vec3::Zero())), MapFit::Breaks);
        QCOMPARE(mapFit(graph, rotation(0.05, Vec3::Zero())), MapFit::Reshapes);
        QCOMPARE(mapFit(graph, mirror(Vec3(1, 0, 0), Vec3(1, 5, 0))), MapFit::Exact);
    }

    void mirroredGraphsReadFromTheOtherEnd()
    {
        std::mt19937_64 rng(33);
        CurveSpec spec = withClampedEnds(randomSpec(rng, CurveKind::Function, false, 5, 2));
        const CurveSpec mirrored = mappedSpec(spec, mirror(Vec3(0, 0, 0), Vec3(0, 1, 0)));
        QCOMPARE(mirrored.points.front().x(), -spec.points.back().x());
        QCOMPARE(mirrored.points.back().y(), spec.points.front().y());
        // y(x) mirrored in x = 0 has slope -y'(-x): the old end's slope, negated, now starts it
        QCOMPARE(mirrored.start.slope, -spec.end.slope);
        QCOMPARE(mirrored.end.slope, -spec.start.slope);
    }

    void planeCurvesStayInThePlane()
    {
        std::mt19937_64 rng(34);
        const CurveSpec spec = randomSpec(rng, CurveKind::Hermite, false, 6, 2);
        const CurveSpec out = mappedSpec(spec, rotation(0.3, Vec3(1, 1, 1), Vec3(1, 1, 0)).after(translation(Vec3(0, 0, 5))));
        for (std::size_t i = 0; i < out.points.size(); ++i)
            QVERIFY(out.points[i].z() == 0.0 && out.tangents[i].z() == 0.0);
    }

    void mapsCompose()
    {
        const AffineMap turn = rotation(pi / 3, Vec3(1, 0, 0));
        const AffineMap both = translation(Vec3(0, 2, 0)).after(turn);
        const Vec3 p(4, 5, 0);
        QVERIFY((both(p) - (turn(p) + Vec3(0, 2, 0))).norm() < 1e-14);
        QVERIFY(isSimilarity(both));
        QVERIFY(isSimilarity(mirror(Vec3(0, 0, 0), Vec3(1, 1, 0))));
        QVERIFY(!isSimilarity(scaling(Vec3(1, 2, 1), Vec3::Zero())));
        // a quarter turn is exact: (1, 0) goes to (0, 1) with no rounding left in x
        QCOMPARE(rotation(pi / 2, Vec3::Zero())(Vec3(1, 0, 0)), Vec3(0, 1, 0));
        // degenerate input gives the identity, not NaN
        QCOMPARE(mirror(Vec3(1, 1, 0), Vec3(1, 1, 0))(p), p);
        QCOMPARE(rotation(1.0, Vec3::Zero(), Vec3::Zero())(p), p);
    }
};

QTEST_APPLESS_MAIN(AffineMapTest)
#include "tst_affine_map.moc"
