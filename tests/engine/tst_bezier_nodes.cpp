// Bézier node types: the partner handle of a smooth node turns opposite keeping its length, a
// symmetric one mirrors, a corner's stays; enforcing a type makes the joint G1 (smooth) or C1
// (symmetric) as engine::joints() measures it; the geometry's type is detected back.

#include "engine/bezier_nodes.h"
#include "engine/continuity.h"
#include "support/engine_support.h"

#include <QTest>

using namespace curves::engine;
using curves::test::buildOrFail;

namespace {

CurveSpec kinked()  // two pieces meeting at (10, 0) with handles at right angles
{
    CurveSpec spec;
    spec.kind = CurveKind::Bezier;
    spec.points = {Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(8, 0, 0), Vec3(10, 0, 0), Vec3(10, 3, 0), Vec3(17, -5, 0), Vec3(20, 0, 0)};
    return spec;
}

}  // namespace

class BezierNodesTest final : public QObject {
    Q_OBJECT

private slots:
    void lettersRoundTrip()
    {
        for (NodeType t : {NodeType::Corner, NodeType::Smooth, NodeType::Symmetric})
            QCOMPARE(nodeFromLetter(nodeLetter(t)), std::optional<NodeType>(t));
        QVERIFY(!nodeFromLetter('x'));
    }

    void handlesOfOpenAndClosedCurves()
    {
        CurveSpec spec = kinked();
        QCOMPARE(handlesOf(spec, 0).in, -1);
        QCOMPARE(handlesOf(spec, 0).out, 1);
        QCOMPARE(handlesOf(spec, 3).in, 2);
        QCOMPARE(handlesOf(spec, 3).out, 4);
        QCOMPARE(handlesOf(spec, 6).out, -1);
        QCOMPARE(handlesOf(spec, 4).in, -1);  // a handle has no handles
        spec.points.pop_back();
        spec.closed = true;  // 6 points: anchors 0 and 3
        QCOMPARE(handlesOf(spec, 0).in, 5);
    }

    void partnerHandles()
    {
        const Vec3 a(10, 0, 0), other(8, 0, 0);
        QCOMPARE(partnerHandle(NodeType::Corner, a, Vec3(10, 3, 0), other), other);
        QVERIFY((partnerHandle(NodeType::Smooth, a, Vec3(10, 3, 0), other) - Vec3(10, -2, 0)).norm() < 1e-15);
        QCOMPARE(partnerHandle(NodeType::Symmetric, a, Vec3(13, 4, 0), other), Vec3(7, -4, 0));
        QCOMPARE(partnerHandle(NodeType::Smooth, a, a, other), other);  // onto the anchor: no direction
    }

    void enforcedTypesAreWhatTheJointsMeasure()
    {
        CurveSpec spec = kinked();
        QCOMPARE(detectedNodeType(spec, 3), NodeType::Corner);
        QCOMPARE(joints(buildOrFail(spec)).front().level, Joint::Level::G0);
        enforceNodeType(spec, 3, NodeType::Smooth);
        QCOMPARE(detectedNodeType(spec, 3), NodeType::Smooth);
        QVERIFY(std::abs((spec.points[2] - spec.points[3]).norm() - 2.0) < 1e-12);  // lengths kept
        QVERIFY(std::abs((spec.points[4] - spec.points[3]).norm() - 3.0) < 1e-12);
        QVERIFY(joints(buildOrFail(spec)).front().level >= Joint::Level::G1);
        enforceNodeType(spec, 3, NodeType::Symmetric);
        QCOMPARE(detectedNodeType(spec, 3), NodeType::Symmetric);
        QVERIFY(((spec.points[4] - spec.points[3]) + (spec.points[2] - spec.points[3])).norm() < 1e-12);
        // the curve's ends are corners whatever is asked
        const CurveSpec before = spec;
        enforceNodeType(spec, 0, NodeType::Symmetric);
        QCOMPARE(spec, before);
    }
};

QTEST_APPLESS_MAIN(BezierNodesTest)
#include "tst_bezier_nodes.moc"
