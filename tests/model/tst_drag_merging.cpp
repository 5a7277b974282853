// One gesture is one undo step: ten moves of a drag give one entry, two drags give two, a drag
// back to its start leaves none, a save (setClean) ends merging, and a tension slider drag is one
// step too. Numeric edits (gesture 0) never merge.

#include "support/model_support.h"

using namespace curves;
using namespace curves::model;
using engine::CurveKind;
using engine::Vec3;

class DragMerging final : public QObject {
    Q_OBJECT

private:
    Document doc;
    Editor editor{doc};
    CurveId id;

    void drag(quint64 gesture, const Vec3& from, const Vec3& to, int steps)
    {
        for (int k = 1; k <= steps; ++k)
            editor.movePoints(id, {2}, {Vec3(from + (to - from) * (double(k) / steps))}, gesture);
    }

private slots:
    void init()
    {
        Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::Cardinal, curves::test::zigzag(6)));
        doc.reset(p);
        id = doc.curveAt(0).id;
    }

    void tenMovesOfOneDragAreOneStep()
    {
        const Vec3 start = doc.curve(id)->spec.points[2];
        drag(editor.beginGesture(), start, Vec3(50, 50, 0), 10);
        QCOMPARE(doc.undoStack().count(), 1);
        QCOMPARE(doc.curve(id)->spec.points[2], Vec3(50, 50, 0));
        doc.undoStack().undo();
        QCOMPARE(doc.curve(id)->spec.points[2], start);
    }

    void twoDragsAreTwoSteps()
    {
        const Vec3 start = doc.curve(id)->spec.points[2];
        drag(editor.beginGesture(), start, Vec3(50, 50, 0), 5);
        drag(editor.beginGesture(), Vec3(50, 50, 0), Vec3(0, 0, 0), 5);
        QCOMPARE(doc.undoStack().count(), 2);
    }

    void aDragBackToItsStartLeavesNoStep()
    {
        const Vec3 start = doc.curve(id)->spec.points[2];
        const quint64 g = editor.beginGesture();
        drag(g, start, Vec3(50, 50, 0), 5);
        drag(g, Vec3(50, 50, 0), start, 5);
        QCOMPARE(doc.undoStack().count(), 0);
        QCOMPARE(doc.curve(id)->spec.points[2], start);
        QVERIFY(doc.undoStack().isClean());
    }

    void aSaveEndsMerging()
    {
        const quint64 g = editor.beginGesture();
        drag(g, Vec3(0, 0, 0), Vec3(10, 0, 0), 3);
        doc.undoStack().setClean();
        drag(g, Vec3(10, 0, 0), Vec3(20, 0, 0), 3);
        QCOMPARE(doc.undoStack().count(), 2);
        QVERIFY(!doc.undoStack().isClean());
    }

    void numericEditsNeverMerge()
    {
        editor.setPointCoordinates(id, 2, Vec3(1, 1, 0));
        editor.setPointCoordinates(id, 2, Vec3(2, 2, 0));
        QCOMPARE(doc.undoStack().count(), 2);
    }

    void movesOfOtherPointsDoNotMerge()
    {
        const quint64 g = editor.beginGesture();
        editor.movePoints(id, {2}, {Vec3(1, 1, 0)}, g);
        editor.movePoints(id, {3}, {Vec3(1, 1, 0)}, g);
        QCOMPARE(doc.undoStack().count(), 2);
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
};

QTEST_GUILESS_MAIN(DragMerging)
#include "tst_drag_merging.moc"
