// Bézier node types: the partner handle of a smooth node turns opposite keeping its length, a
// symmetric one mirrors, a corner's stays; enforcing a type makes the joint G1 (smooth) or C1
// (symmetric) as engine::joints() measures it; the geometry's type is detected back.

#include "engine/bezier_nodes.h"
#include "engine/continuity.h"
#include "engine/conversion.h"
#include "engine/split_join.h"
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

    void storedTypesFollowInsertedAndRemovedGroups()
    {
        CurveSpec spec = kinked();  // anchors 0, 3, 6
        QCOMPARE(anchorCount(spec), 3);
        QCOMPARE(nodeTypeAt(spec, 3), NodeType::Corner);  // none stored: corners
        setNodeType(spec, 3, NodeType::Symmetric);
        QCOMPARE(spec.nodes, (std::vector{NodeType::Corner, NodeType::Symmetric, NodeType::Corner}));
        setNodeType(spec, 4, NodeType::Smooth);  // a handle has no type
        QCOMPARE(nodeTypeAt(spec, 4), NodeType::Corner);
        QCOMPARE(spec.nodes[1], NodeType::Symmetric);
        // an anchor with its controls inserted in the first piece (as a split there does): c, a, c
        spec.points.insert(spec.points.begin() + 2, {Vec3(4, 2, 0), Vec3(5, 2, 0), Vec3(6, 2, 0)});
        insertNodes(spec, 2, 3, {NodeType::Smooth});
        QCOMPARE(spec.nodes, (std::vector{NodeType::Corner, NodeType::Smooth, NodeType::Symmetric, NodeType::Corner}));
        QCOMPARE(nodeTypeAt(spec, 6), NodeType::Symmetric);  // the old anchor 3 moved on by three
        QCOMPARE(nodesAmong(spec, 2, 3), std::vector{NodeType::Smooth});
        eraseNodes(spec, 2, 3);
        spec.points.erase(spec.points.begin() + 2, spec.points.begin() + 5);
        QCOMPARE(spec.nodes, (std::vector{NodeType::Corner, NodeType::Symmetric, NodeType::Corner}));
        // the open end's anchor goes with the two controls before it
        eraseNodes(spec, 4, 3);
        QCOMPARE(spec.nodes, (std::vector{NodeType::Corner, NodeType::Symmetric}));
        // nothing but corners is spelled as no list at all
        setNodeType(spec, 3, NodeType::Corner);
        QVERIFY(spec.nodes.empty());
    }

    void fittingDropsTypesOfOtherKindsAndMendsTheLength()
    {
        CurveSpec spec = kinked();
        spec.nodes = {NodeType::Smooth};
        fitNodes(spec);
        QCOMPARE(spec.nodes, (std::vector{NodeType::Smooth, NodeType::Corner, NodeType::Corner}));
        spec.kind = CurveKind::CatmullRom;
        fitNodes(spec);
        QVERIFY(spec.nodes.empty());
    }

    void editsOfTheCurveKeepTheTypes()
    {
        CurveSpec spec = kinked();
        spec.points.insert(spec.points.end(), {Vec3(23, 5, 0), Vec3(27, 5, 0), Vec3(30, 0, 0)});  // anchors 0, 3, 6, 9
        spec.nodes = {NodeType::Corner, NodeType::Smooth, NodeType::Symmetric, NodeType::Corner};
        const std::optional<CurveSpec> reversed = reversedSpec(spec);
        QVERIFY(reversed);
        QCOMPARE(reversed->nodes, (std::vector{NodeType::Corner, NodeType::Symmetric, NodeType::Smooth, NodeType::Corner}));
        const std::optional<SplitResult> split = splitAtPoint(spec, buildOrFail(spec), 6);
        QVERIFY(split && split->parts.size() == 2);
        QCOMPARE(split->parts[0].nodes, (std::vector{NodeType::Corner, NodeType::Smooth, NodeType::Symmetric}));
        // the cut anchor keeps its type at both new ends (so a join can restore it)
        QCOMPARE(split->parts[1].nodes, (std::vector{NodeType::Symmetric, NodeType::Corner}));
    }

    void conversionAndSplittingFindTheTypesInTheGeometry()
    {
        CurveSpec spec;
        spec.kind = CurveKind::CatmullRom;  // uniform Catmull-Rom is C1 in t: its joints are symmetric nodes
        spec.points = {Vec3(0, 0, 0), Vec3(10, 5, 0), Vec3(20, -3, 0), Vec3(30, 4, 0)};
        const CurveSpec bezier = convertedSpec(spec, buildOrFail(spec), CurveKind::Bezier);
        QCOMPARE(bezier.nodes, (std::vector{NodeType::Corner, NodeType::Symmetric, NodeType::Symmetric, NodeType::Corner}));
        QVERIFY(convertedSpec(bezier, buildOrFail(bezier), CurveKind::Natural).nodes.empty());
        // a point inserted on a piece is smooth: de Casteljau's handles are collinear
        const PointInsertion inserted = insertedOnCurve(kinked(), buildOrFail(kinked()), 1, 0.3);
        QCOMPARE(inserted.index, 6);
        QCOMPARE(nodeTypeAt(inserted.spec, 6), NodeType::Smooth);
        QCOMPARE(detectedNodeType(inserted.spec, 6, 1e-7, 1e-7), NodeType::Smooth);
    }
};

QTEST_APPLESS_MAIN(BezierNodesTest)
#include "tst_bezier_nodes.moc"
