// A drag is one undo step, pushed when it ends: the document follows every move live, the stack
// stays untouched until commit, a cancelled drag leaves the stack exactly as it was (redo history
// included), a drag back to its start leaves no step, a locked curve refuses, and committing does
// not re-solve the curve again. A tension slider drag merges into one step; a save ends merging;
// numeric edits never merge.

#include "model/point_drag.h"
#include "support/model_support.h"

#include <QSignalSpy>

using namespace curves;
using namespace curves::model;
using engine::CurveKind;
using engine::Vec3;

class PointDragTest final : public QObject {
    Q_OBJECT

private:
    Document doc;
    Editor editor{doc};
    CurveId id;

    Vec3 point(int i) const { return doc.curve(id)->spec.points[std::size_t(i)]; }

    void moveAlong(PointDrag& drag, const Vec3& from, const Vec3& to, int steps)
    {
        for (int k = 1; k <= steps; ++k)
            drag.moveTo({Vec3(from + (to - from) * (double(k) / steps))});
    }

private slots:
    void init()
    {
        Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::Cardinal, curves::test::zigzag(6)));
        doc.reset(p);
        id = doc.curveAt(0).id;
    }

    void aDragFollowsLiveAndIsOneStepWhenItEnds()
    {
        const Vec3 start = point(2);
        auto drag = editor.beginPointDrag(id, {2});
        QVERIFY(drag);
        moveAlong(*drag, start, Vec3(50, 50, 0), 10);
        QCOMPARE(point(2), Vec3(50, 50, 0));
        QVERIFY(curves::test::geometryIsFresh(doc));
        QCOMPARE(doc.undoStack().count(), 0);  // nothing on the stack while the drag goes on
        QVERIFY(drag->commit());
        QCOMPARE(doc.undoStack().count(), 1);
        QCOMPARE(doc.undoStack().text(0), QStringLiteral("Move point 2"));
        doc.undoStack().undo();
        QCOMPARE(point(2), start);
        doc.undoStack().redo();
        QCOMPARE(point(2), Vec3(50, 50, 0));
    }

    void aBezierNodeMovesItsHandlesAsItsTypeSays()
    {
        using engine::NodeType;
        Project p;
        p.curves.push_back(curves::test::makeCurve(
            CurveKind::Bezier, {Vec3(0, 0, 0), Vec3(3, 4, 0), Vec3(8, 0, 0), Vec3(10, 0, 0), Vec3(12, 0, 0),
                                Vec3(17, -5, 0), Vec3(20, 0, 0)}));
        doc.reset(p);
        id = doc.curveAt(0).id;
        // an anchor carries both its handles
        {
            auto drag = editor.beginPointDrag(id, {3});
            QCOMPARE(drag->indices().size(), std::size_t(1));  // the user's points only
            drag->moveTo({Vec3(11, 2, 0)});
            QCOMPARE(point(2), Vec3(9, 2, 0));
            QCOMPARE(point(4), Vec3(13, 2, 0));
            QVERIFY(drag->commit());
            QCOMPARE(doc.undoStack().text(0), QStringLiteral("Move point 3"));
            doc.undoStack().undo();
            QCOMPARE(point(2), Vec3(8, 0, 0));
            QCOMPARE(point(4), Vec3(12, 0, 0));
        }
        // a corner's other handle stays; a smooth node's turns, keeping its length; a symmetric one mirrors
        const std::pair<NodeType, Vec3> expected[] = {{NodeType::Corner, Vec3(8, 0, 0)},
                                                      {NodeType::Smooth, Vec3(10 - 2 * 0.6, -2 * 0.8, 0)},
                                                      {NodeType::Symmetric, Vec3(7, -4, 0)}};
        for (const auto& [type, partner] : expected) {
            editor.setNodeType(id, {3}, type);
            auto drag = editor.beginPointDrag(id, {4});
            moveAlong(*drag, point(4), Vec3(13, 4, 0), 5);
            QCOMPARE(point(4), Vec3(13, 4, 0));
            QVERIFY2((point(2) - partner).norm() < 1e-12, qPrintable(QString::number(int(type))));
            const int steps = doc.undoStack().index();
            QVERIFY(drag->commit());
            QCOMPARE(doc.undoStack().index(), steps + 1);  // both handles in one step
            doc.undoStack().undo();
            QCOMPARE(point(2), Vec3(8, 0, 0));
            QCOMPARE(point(4), Vec3(12, 0, 0));
        }
    }

    void cancellingLeavesTheStackAsItWasRedoIncluded()
    {
        editor.setPointCoordinates(id, 1, Vec3(3, 3, 0));
        editor.setPointCoordinates(id, 1, Vec3(4, 4, 0));
        doc.undoStack().undo();  // one step to redo
        const Vec3 start = point(2);
        auto drag = editor.beginPointDrag(id, {2, 3});
        drag->moveTo({Vec3(40, 0, 0)});  // one position for two points: refused
        QCOMPARE(point(2), start);
        for (int k = 1; k <= 4; ++k)
            drag->moveTo({Vec3(10.0 * k, 0, 0), Vec3(10.0 * k, 5, 0)});
        QVERIFY(point(2) != start);
        drag->cancel();
        QCOMPARE(point(2), start);
        QCOMPARE(doc.undoStack().count(), 2);
        QCOMPARE(doc.undoStack().index(), 1);
        QVERIFY(doc.undoStack().canRedo());
        QVERIFY(curves::test::geometryIsFresh(doc));
        doc.undoStack().redo();
        QCOMPARE(point(1), Vec3(4, 4, 0));
    }

    void anUnfinishedDragCancelsWhenItGoes()
    {
        const Vec3 start = point(4);
        {
            auto drag = editor.beginPointDrag(id, {4});
            drag->moveTo({Vec3(9, 9, 0)});
        }
        QCOMPARE(point(4), start);
        QCOMPARE(doc.undoStack().count(), 0);
    }

    void aDragBackToItsStartLeavesNoStep()
    {
        const Vec3 start = point(2);
        auto drag = editor.beginPointDrag(id, {2});
        moveAlong(*drag, start, Vec3(50, 50, 0), 5);
        moveAlong(*drag, Vec3(50, 50, 0), start, 5);
        QVERIFY(!drag->commit());
        QCOMPARE(doc.undoStack().count(), 0);
        QCOMPARE(point(2), start);
        QVERIFY(doc.undoStack().isClean());
    }

    void aCommittedDragEndsTheRedoHistoryLikeAnyEdit()
    {
        editor.setPointCoordinates(id, 1, Vec3(3, 3, 0));
        doc.undoStack().undo();
        auto drag = editor.beginPointDrag(id, {2});
        drag->moveTo({Vec3(7, 7, 0)});
        drag->commit();
        QVERIFY(!doc.undoStack().canRedo());
        QCOMPARE(doc.undoStack().count(), 1);
    }

    void committingDoesNotSolveTheCurveAgain()
    {
        auto drag = editor.beginPointDrag(id, {3});
        drag->moveTo({Vec3(8, 1, 0)});
        QSignalSpy geometry(&doc, &Document::geometryChanged);
        drag->commit();
        QCOMPARE(geometry.count(), 0);
    }

    void aTangentDragIsOneStep()
    {
        Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::Hermite, curves::test::zigzag(4)));
        doc.reset(p);
        const CurveId h = doc.curveAt(0).id;
        auto drag = editor.beginTangentDrag(h, 1);
        QVERIFY(drag);
        drag->moveTo({Vec3(0, 2, 0)});
        drag->moveTo({Vec3(0, 3, 0)});
        QVERIFY(drag->commit());
        QCOMPARE(doc.undoStack().text(0), QStringLiteral("Set tangent 1"));
        QCOMPARE(doc.curve(h)->spec.tangents[1], Vec3(0, 3, 0));
    }

    void aLockedCurveRefusesADrag()
    {
        editor.setLocked(id, true);
        QVERIFY(!editor.beginPointDrag(id, {1}));
        QVERIFY(!editor.beginPointDrag(CurveId{999}, {1}));
        editor.setLocked(id, false);
        QVERIFY(!editor.beginPointDrag(id, {99}));  // no such point
    }

    void aPlaneCurveLeavingItsPlaneBecomes3DInTheSameStep()
    {
        const Vec3 start = point(0);
        const int steps = doc.undoStack().count();
        {
            auto cancelled = editor.beginPointDrag(id, {0});
            cancelled->moveTo({Vec3(1, 2, 3)});
            QCOMPARE(point(0), Vec3(1, 2, 3));
            QCOMPARE(doc.curve(id)->spec.dimension, 3);  // live: the curve is 3-D while it is out of the plane
            cancelled->moveTo({Vec3(1, 2, 0)});
            QCOMPARE(doc.curve(id)->spec.dimension, 2);  // and flat again when it comes back
            cancelled->moveTo({Vec3(1, 2, 3)});
        }  // cancelled: everything as it was
        QCOMPARE(point(0), start);
        QCOMPARE(doc.curve(id)->spec.dimension, 2);
        QCOMPARE(doc.undoStack().count(), steps);
        auto drag = editor.beginPointDrag(id, {0});
        drag->moveTo({Vec3(1, 2, 3)});
        QVERIFY(drag->commit());
        QCOMPARE(doc.undoStack().count(), steps + 1);
        QCOMPARE(doc.curve(id)->spec.dimension, 3);
        doc.undoStack().undo();
        QCOMPARE(point(0), start);
        QCOMPARE(doc.curve(id)->spec.dimension, 2);
    }

    void aGraphKeepsZeroZ()
    {
        const auto graph = editor.addCurve(CurveKind::Function, {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 0, 0)});
        auto drag = editor.beginPointDrag(graph, {1});
        drag->moveTo({Vec3(1, 2, 3)});
        QCOMPARE(doc.curve(graph)->spec.points[1], Vec3(1, 2, 0));
        QCOMPARE(doc.curve(graph)->spec.dimension, 2);
    }

    void aTensionSliderDragIsOneStep()
    {
        const quint64 g = editor.beginGesture();
        for (int k = 1; k <= 20; ++k)
            editor.setTension(id, k * 0.04, g);
        QCOMPARE(doc.undoStack().count(), 1);
        QCOMPARE(doc.undoStack().text(0), QStringLiteral("Set tension to 0.80"));
        QCOMPARE(doc.curve(id)->spec.tension, 0.8);
        doc.undoStack().undo();
        QCOMPARE(doc.curve(id)->spec.tension, 0.0);
    }

    void aSaveEndsMerging()
    {
        const quint64 g = editor.beginGesture();
        editor.setTension(id, 0.1, g);
        doc.undoStack().setClean();
        editor.setTension(id, 0.2, g);
        QCOMPARE(doc.undoStack().count(), 2);
        QVERIFY(!doc.undoStack().isClean());
    }

    void numericEditsNeverMerge()
    {
        editor.setPointCoordinates(id, 2, Vec3(1, 1, 0));
        editor.setPointCoordinates(id, 2, Vec3(2, 2, 0));
        editor.setTension(id, 0.3);
        editor.setTension(id, 0.4);
        QCOMPARE(doc.undoStack().count(), 4);
    }
};

QTEST_GUILESS_MAIN(PointDragTest)
#include "tst_point_drag.moc"
