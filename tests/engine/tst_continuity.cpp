// Continuity at the joints: natural and B-splines are G2 everywhere (the wrap of a closed one
// too), Catmull-Rom is G1 with curvature jumps, a hand-made Bézier chain is G1 where its handles
// are collinear (whatever their lengths) and G0 at a kink whose angle is measured exactly, and a
// vanished handle (a cusp) has no tangent.

#include "engine/continuity.h"
#include "support/engine_support.h"

#include <QTest>

#include <numbers>
#include <random>

using namespace curves::engine;
using curves::test::buildOrFail;
using curves::test::randomSpec;

namespace {

CurveSpec bezierChain(const Vec3& handleIn, const Vec3& handleOut)
{
    // two pieces meeting at (10, 0, 0), the handles there given
    CurveSpec spec;
    spec.kind = CurveKind::Bezier;
    const Vec3 joint(10, 0, 0);
    spec.points = {Vec3(0, 0, 0), Vec3(3, 4, 0), joint + handleIn, joint, joint + handleOut, Vec3(17, -5, 0), Vec3(20, 0, 0)};
    return spec;
}

}  // namespace

class ContinuityTest final : public QObject {
    Q_OBJECT

private slots:
    void naturalAndBSplinesAreG2Everywhere()
    {
        std::mt19937_64 rng(11);
        for (CurveKind kind : {CurveKind::Natural, CurveKind::BSpline})
            for (bool closed : {false, true})
                for (int dimension : {2, 3}) {
                    const PiecewiseCurve curve = buildOrFail(randomSpec(rng, kind, closed, 12, dimension));
                    const auto found = joints(curve);
                    QCOMPARE(int(found.size()), curve.segmentCount() - (closed ? 0 : 1));
                    for (const Joint& j : found) {
                        QCOMPARE(j.level, Joint::Level::G2);
                        QVERIFY(j.angle < 1e-9 && j.curvatureJump < 1e-8);
                        QVERIFY(j.curvatureBefore > 0.0);
                    }
                    if (closed)
                        QVERIFY(found.back().before == curve.segmentCount() - 1 && found.back().after == 0);
                }
    }

    void catmullRomIsG1WithCurvatureJumps()
    {
        std::mt19937_64 rng(12);
        const PiecewiseCurve curve = buildOrFail(randomSpec(rng, CurveKind::CatmullRom, false, 12, 2));
        int jumps = 0;
        for (const Joint& j : joints(curve)) {
            QVERIFY(j.level == Joint::Level::G1 || j.level == Joint::Level::G2);
            QVERIFY(j.angle < 1e-9);
            jumps += j.level == Joint::Level::G1 && j.curvatureJump > 1e-3;
        }
        QVERIFY(jumps > 5);
    }

    void aBezierChainIsG1WhereItsHandlesAreCollinear()
    {
        // collinear handles of different lengths: G1 (not C1), the curvature jumps
        const auto smooth = joints(buildOrFail(bezierChain(Vec3(-1, 0, 0), Vec3(3, 0, 0))));
        QCOMPARE(smooth.size(), std::size_t(1));
        QCOMPARE(smooth[0].level, Joint::Level::G1);
        QCOMPARE(smooth[0].angle, 0.0);
        QCOMPARE(smooth[0].gap, 0.0);
        // a right-angle kink, measured exactly
        const auto kink = joints(buildOrFail(bezierChain(Vec3(-1, 0, 0), Vec3(0, 2, 0))));
        QCOMPARE(kink[0].level, Joint::Level::G0);
        QVERIFY(std::abs(kink[0].angle - std::numbers::pi / 2) < 1e-15);
        // turning back on itself: pi
        const auto back = joints(buildOrFail(bezierChain(Vec3(-1, 0, 0), Vec3(-2, 0, 0))));
        QVERIFY(std::abs(back[0].angle - std::numbers::pi) < 1e-15);
        // a handle on its anchor: no tangent there, so no G1
        const auto cusp = joints(buildOrFail(bezierChain(Vec3(0, 0, 0), Vec3(3, 0, 0))));
        QVERIFY(!cusp[0].tangentsDefined);
        QCOMPARE(cusp[0].level, Joint::Level::G0);
        QCOMPARE(cusp[0].angle, 0.0);
    }

    void curvatureVectorsAgreeAtAG2Join()
    {
        // mirror-symmetric handles about the joint with the neighbours placed symmetrically: the
        // two sides have equal curvature vectors, so a hand-made chain can be G2
        CurveSpec spec;
        spec.kind = CurveKind::Bezier;
        spec.points = {Vec3(0, 2, 0), Vec3(3, 0.5, 0), Vec3(7, 0, 0), Vec3(10, 0, 0), Vec3(13, 0, 0), Vec3(17, 0.5, 0), Vec3(20, 2, 0)};
        const auto found = joints(buildOrFail(spec));
        QCOMPARE(found[0].level, Joint::Level::G2);
        QVERIFY(std::abs(found[0].curvatureBefore - found[0].curvatureAfter) < 1e-15);
        // the same shape with one side bending the other way: G1 with a full jump (an inflection
        // where the curvature vector flips)
        spec.points[5].y() = -0.5;
        spec.points[6].y() = -2;
        const auto flipped = joints(buildOrFail(spec));
        QCOMPARE(flipped[0].level, Joint::Level::G1);
        QVERIFY(std::abs(flipped[0].curvatureJump - 2.0) < 1e-12);
    }

    void aSingleSegmentHasNoJoints()
    {
        CurveSpec spec;
        spec.kind = CurveKind::Bezier;
        spec.points = {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 1, 0), Vec3(3, 0, 0)};
        QVERIFY(joints(buildOrFail(spec)).empty());
    }
};

QTEST_APPLESS_MAIN(ContinuityTest)
#include "tst_continuity.moc"
