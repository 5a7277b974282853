// A seeded random sequence of 2000 edits of every kind through the Editor: after every step the
// document's cached geometry equals a fresh solve of its specs; undoing everything restores the
// initial project exactly, and redoing everything restores the final one exactly.

#include "model/point_drag.h"
#include "support/model_support.h"

#include <random>

using namespace curves;
using namespace curves::model;
using engine::CurveKind;
using engine::Vec3;

class RandomEdits final : public QObject {
    Q_OBJECT
private slots:
    void twoThousandRandomEditsUndoAndRedoExactly()
    {
        Document doc;
        Editor editor(doc);
        Project initial;
        initial.curves.push_back(curves::test::makeCurve(CurveKind::Natural, curves::test::zigzag(8), QStringLiteral("A")));
        initial.curves.push_back(curves::test::makeCurve(CurveKind::Bezier, curves::test::zigzag(10), QStringLiteral("B")));
        initial.curves.push_back(curves::test::makeCurve(CurveKind::Hermite, curves::test::zigzag(6), QStringLiteral("C")));
        doc.reset(initial);
        const Project start = doc.project();

        std::mt19937_64 rng(2026);
        std::uniform_real_distribution<double> u(-50, 50);
        auto pick = [&](int n) { return std::uniform_int_distribution<int>(0, std::max(n - 1, 0))(rng); };
        auto anyCurve = [&] { return doc.curveAt(pick(doc.curveCount())).id; };
        auto pointCount = [&](CurveId id) { return int(doc.curve(id)->spec.points.size()); };
        int applied = 0;
        for (int step = 0; step < 2000; ++step) {
            if (doc.curveCount() == 0)
                editor.addCurve(CurveKind::CatmullRom, curves::test::zigzag(5));
            const CurveId id = anyCurve();
            const int n = pointCount(id);
            const int before = doc.undoStack().index();
            switch (pick(17)) {
            case 0: editor.movePoints(id, {pick(n)}, {Vec3(u(rng), u(rng), 0)}); break;
            case 1: editor.setPointCoordinates(id, pick(n), Vec3(u(rng), u(rng), 0)); break;
            case 2: editor.appendPoint(id, Vec3(u(rng), u(rng), 0)); break;
            case 3: editor.insertPoint(id, pick(n + 1), Vec3(u(rng), u(rng), 0)); break;
            case 4: if (doc.solved(id)) editor.insertPointOnCurve(id, pick(doc.solved(id)->segmentCount()), 0.37); break;
            case 5: if (n > 5) editor.deletePoints(id, {pick(n), pick(n)}); break;
            case 6: editor.convertKind(id, engine::allCurveKinds[pick(8)]); break;
            case 7: editor.setClosed(id, !doc.curve(id)->spec.closed); break;
            case 8: editor.setTension(id, u(rng) / 60.0, editor.beginGesture()); break;
            case 9: editor.setParameterization(id, engine::allParameterizations[pick(3)]); break;
            case 10: editor.setEndCondition(id, pick(2) == 1, {engine::EndCondition::Type(pick(2)), Vec3(u(rng), u(rng), 0), u(rng)}); break;
            case 11: editor.reverse(id); break;
            case 12: editor.moveTangent(id, pick(n), Vec3(u(rng), u(rng), 0)); break;
            case 13: if (doc.curveCount() < 6) editor.addCurve(engine::allCurveKinds[pick(8)], curves::test::zigzag(7)); break;
            case 14: if (doc.curveCount() > 1) editor.removeCurves({id}); break;
            case 15: editor.moveCurve(id, pick(doc.curveCount())); break;
            case 16:
                if (auto drag = editor.beginPointDrag(id, {pick(n)})) {
                    for (int k = 0; k < 3; ++k)
                        drag->moveTo({Vec3(u(rng), u(rng), 0)});
                    if (pick(2) == 1)
                        drag->commit();  // else it cancels as it goes
                }
                break;
            }
            applied += doc.undoStack().index() != before ? 1 : 0;
            QVERIFY2(curves::test::geometryIsFresh(doc), qPrintable(QString("after step %1").arg(step)));
        }
        QVERIFY(applied > 1200);
        const Project end = doc.project();
        while (doc.undoStack().canUndo()) {
            doc.undoStack().undo();
            if (doc.undoStack().index() % 97 == 0)
                QVERIFY(curves::test::geometryIsFresh(doc));
        }
        QVERIFY(doc.project() == start);
        QVERIFY(curves::test::geometryIsFresh(doc));
        while (doc.undoStack().canRedo())
            doc.undoStack().redo();
        QVERIFY(doc.project() == end);
        QVERIFY(curves::test::geometryIsFresh(doc));
    }
};

QTEST_GUILESS_MAIN(RandomEdits)
#include "tst_random_edits.moc"
