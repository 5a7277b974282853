// Selection is not an edit (the undo stack never sees it); it follows the current curve and
// shifts or drops selected indices when points are inserted or removed.

#include "model/selection.h"
#include "support/model_support.h"

#include <QSignalSpy>

using namespace curves;
using namespace curves::model;
using engine::CurveKind;
using engine::Vec3;

class SelectionTest final : public QObject {
    Q_OBJECT

private:
    Document doc;
    Editor editor{doc};

private slots:
    void init()
    {
        Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::Natural, curves::test::zigzag(8), QStringLiteral("A")));
        p.curves.push_back(curves::test::makeCurve(CurveKind::CatmullRom, curves::test::zigzag(4), QStringLiteral("B")));
        doc.reset(p);
    }

    void selectionModesAndTheCurrentCurve()
    {
        Selection s(doc);
        s.setCurrentCurve(doc.curveAt(0).id);
        QSignalSpy spy(&s, &Selection::pointsSelectionChanged);
        s.selectPoints({5, 1, 1, 40});
        QCOMPARE(s.points(), (std::vector<int>{1, 5}));
        s.selectPoints({2}, Selection::Mode::Add);
        QCOMPARE(s.points(), (std::vector<int>{1, 2, 5}));
        s.selectPoints({2, 3}, Selection::Mode::Toggle);
        QCOMPARE(s.points(), (std::vector<int>{1, 3, 5}));
        QCOMPARE(spy.count(), 3);
        s.setCurrentCurve(doc.curveAt(1).id);
        QVERIFY(s.points().empty());
        s.selectAllPoints();
        QCOMPARE(s.points().size(), std::size_t(4));
        QCOMPARE(doc.undoStack().count(), 0);
    }

    void selectedIndicesFollowInsertionsAndRemovals()
    {
        Selection s(doc);
        const CurveId a = doc.curveAt(0).id;
        s.setCurrentCurve(a);
        s.selectPoints({2, 5, 6});
        editor.insertPoint(a, 3, Vec3(1, 1, 0));
        QCOMPARE(s.points(), (std::vector<int>{2, 6, 7}));
        editor.deletePoints(a, {2, 7});
        QCOMPARE(s.points(), (std::vector<int>{5}));
        doc.undoStack().undo();  // the points come back; the selected one is pushed to index 6
        QCOMPARE(s.points(), (std::vector<int>{6}));
    }

    void removingTheCurrentCurveMovesToAnother()
    {
        Selection s(doc);
        s.setCurrentCurve(doc.curveAt(1).id);
        editor.removeCurves({doc.curveAt(1).id});
        QCOMPARE(s.currentCurve(), doc.curveAt(0).id);
        doc.reset({});
        QVERIFY(!s.currentCurve().isValid());
    }

    // Whole curves: in document order, the current one among them, following removals; a new
    // current curve outside them replaces them; the last one cannot be toggled off.
    void wholeCurvesForCommandsOnSeveral()
    {
        Selection s(doc);
        const CurveId a = doc.curveAt(0).id, b = doc.curveAt(1).id;
        s.setCurrentCurve(b);
        QCOMPARE(s.curves(), (std::vector<CurveId>{b}));
        QSignalSpy spy(&s, &Selection::curvesSelectionChanged);
        s.toggleCurve(a);
        QCOMPARE(s.curves(), (std::vector<CurveId>{a, b}));
        QCOMPARE(s.currentCurve(), b);
        s.toggleCurve(b);  // the current one leaves: the other becomes current
        QCOMPARE(s.curves(), (std::vector<CurveId>{a}));
        QCOMPARE(s.currentCurve(), a);
        s.toggleCurve(a);
        QCOMPARE(s.curves(), (std::vector<CurveId>{a}));
        s.selectCurves({b, a, CurveId{999}});
        QCOMPARE(s.curves(), (std::vector<CurveId>{a, b}));
        QCOMPARE(spy.count(), 3);
        editor.removeCurves({a});
        QCOMPARE(s.curves(), (std::vector<CurveId>{b}));
        QCOMPARE(s.currentCurve(), b);
        doc.undoStack().undo();
        s.selectCurves({a, b});
        s.setCurrentCurve(b);  // among them: they stay
        QCOMPARE(s.curves().size(), std::size_t(2));
        doc.reset({});
        QVERIFY(s.curves().empty());
    }
};

QTEST_GUILESS_MAIN(SelectionTest)
#include "tst_selection.moc"
