// Every edit is a command on the document's undo stack: each one's redo changes the document and
// emits its fine-grained signals, undo restores the exact previous project, and its History text
// says what it did. Conversions to Bézier keep the shape exactly; inserting on a Bézier curve
// splits it exactly; locked curves refuse geometry edits.

#include "model/document.h"
#include "model/editor.h"
#include "engine/bezier_nodes.h"
#include "support/model_support.h"

#include <QSignalSpy>

using namespace curves;
using namespace curves::model;
using curves::test::makeCurve;
using curves::test::zigzag;
using engine::CurveKind;
using engine::Vec3;

namespace {

// Runs `edit`, then checks: one new entry with `text`, undo gives back `before`, redo gives `after`.
template <typename Edit>
void checkUndoRedo(Document& doc, Edit edit, const QString& text)
{
    const Project before = doc.project();
    const int count = doc.undoStack().count();
    edit();
    QCOMPARE(doc.undoStack().count(), count + 1);
    QCOMPARE(doc.undoStack().text(doc.undoStack().index() - 1), text);
    const Project after = doc.project();
    QVERIFY(!(after == before));
    QVERIFY(curves::test::geometryIsFresh(doc));
    doc.undoStack().undo();
    QVERIFY(doc.project() == before);
    QVERIFY(curves::test::geometryIsFresh(doc));
    doc.undoStack().redo();
    QVERIFY(doc.project() == after);
    QVERIFY(curves::test::geometryIsFresh(doc));
}

}  // namespace

class Commands final : public QObject {
    Q_OBJECT

private:
    Document doc;
    Editor editor{doc};
    CurveId natural, bezier;

private slots:
    void init()
    {
        Project p;
        p.curves.push_back(makeCurve(CurveKind::Natural, zigzag(6), QStringLiteral("Curve 1")));
        p.curves.push_back(makeCurve(CurveKind::Bezier, zigzag(7), QStringLiteral("Curve 2")));
        doc.reset(p);
        natural = doc.curveAt(0).id;
        bezier = doc.curveAt(1).id;
    }

    void addingAndRemovingCurvesIsUndoable()
    {
        QSignalSpy inserted(&doc, &Document::curveInserted);
        checkUndoRedo(doc, [&] { editor.addCurve(CurveKind::CatmullRom, zigzag(4)); }, QStringLiteral("Add Curve 3"));
        QVERIFY(inserted.count() >= 2);  // redo, then redo again after undo
        QCOMPARE(doc.curveAt(2).spec.parameterization, engine::Parameterization::Centripetal);
        QSignalSpy removed(&doc, &Document::curveRemoved);
        checkUndoRedo(doc, [&] { editor.removeCurves({natural}); }, QStringLiteral("Delete Curve 1"));
        QVERIFY(removed.count() >= 1);
        doc.undoStack().undo();
        QCOMPARE(doc.curveAt(0).id, natural);  // back at its row with its id
    }

    void renamingReorderingAndAttributesAreUndoable()
    {
        checkUndoRedo(doc, [&] { editor.renameCurve(natural, QStringLiteral("Wave")); }, QStringLiteral("Rename Curve 1 to Wave"));
        QSignalSpy moved(&doc, &Document::curveMoved);
        checkUndoRedo(doc, [&] { editor.moveCurve(bezier, 0); }, QStringLiteral("Move Curve 2 up"));
        QCOMPARE(moved.first().at(1).toInt(), 1);
        checkUndoRedo(doc, [&] { editor.setVisible(natural, false); }, QStringLiteral("Hide Wave"));
        checkUndoRedo(doc, [&] { editor.setLocked(natural, true); }, QStringLiteral("Lock Wave"));
        CurveStyle style;
        style.color = Qt::red;
        checkUndoRedo(doc, [&] { editor.setStyle(bezier, style); }, QStringLiteral("Set color of Curve 2"));
        checkUndoRedo(doc, [&] { editor.setDocumentProperties(Units::Inches, QString()); }, QStringLiteral("Set units to in"));
    }

    void pointEditsAreUndoableAndSignalled()
    {
        QSignalSpy changed(&doc, &Document::pointsChanged);
        QSignalSpy geometry(&doc, &Document::geometryChanged);
        checkUndoRedo(doc, [&] { editor.movePoints(natural, {2}, {Vec3(1, 2, 0)}); }, QStringLiteral("Move point 2"));
        QCOMPARE(changed.first().at(1).toInt(), 2);
        QCOMPARE(geometry.first().at(2).toInt(), 5);  // natural: the whole curve re-solves
        checkUndoRedo(doc, [&] { editor.movePoints(natural, {1, 3, 4}, {Vec3(0, 0, 0), Vec3(1, 1, 0), Vec3(2, 2, 0)}); },
                      QStringLiteral("Move 3 points"));
        checkUndoRedo(doc, [&] { editor.setPointCoordinates(natural, 0, Vec3(-3, 4, 0)); }, QStringLiteral("Set point 0"));
        QSignalSpy insertedPoints(&doc, &Document::pointsInserted);
        checkUndoRedo(doc, [&] { editor.appendPoint(natural, Vec3(70, 3, 0)); }, QStringLiteral("Add point 6"));
        QCOMPARE(insertedPoints.first().at(1).toInt(), 6);
        checkUndoRedo(doc, [&] { editor.insertPoint(natural, 2, Vec3(15, 9, 0)); }, QStringLiteral("Insert point 2"));
        checkUndoRedo(doc, [&] { editor.deletePoints(natural, {0, 2, 5}); }, QStringLiteral("Delete 3 points"));
    }

    void aLocalKindRecomputesOnlyTheShapedSegments()
    {
        const CurveId cr = editor.addCurve(CurveKind::CatmullRom, zigzag(20));
        QSignalSpy geometry(&doc, &Document::geometryChanged);
        editor.movePoints(cr, {10}, {Vec3(100, 40, 0)});
        QCOMPARE(geometry.count(), 1);
        QCOMPARE(geometry.first().at(1).toInt(), 8);  // segments 8..11
        QCOMPARE(geometry.first().at(2).toInt(), 4);
    }

    void insertingOnABezierCurveSplitsItExactly()
    {
        const engine::PiecewiseCurve before = *doc.solved(bezier);
        const Vec3 expected = before.point(1, 0.3);
        std::optional<int> index;
        checkUndoRedo(doc, [&] { index = editor.insertPointOnCurve(bezier, 1, 0.3); }, QStringLiteral("Insert point on Curve 2"));
        QCOMPARE(*index, 6);
        const engine::PiecewiseCurve& after = *doc.solved(bezier);
        QCOMPARE(after.segmentCount(), 3);
        QVERIFY((doc.curve(bezier)->spec.points[6] - expected).norm() < 1e-12);
        for (double t : {0.0, 0.2, 0.6, 1.0}) {  // the old segment 1 is now segments 1 and 2
            QVERIFY((after.point(1, t) - before.point(1, 0.3 * t)).norm() < 1e-12);
            QVERIFY((after.point(2, t) - before.point(1, 0.3 + 0.7 * t)).norm() < 1e-12);
        }
        QCOMPARE(doc.undoStack().count(), 1);  // one entry, though two commands inside
    }

    void insertingOnAnInterpolatingCurvePassesThroughTheClick()
    {
        const Vec3 at = doc.solved(natural)->point(2, 0.5);
        const auto index = editor.insertPointOnCurve(natural, 2, 0.5);
        QCOMPARE(*index, 3);
        QCOMPARE(doc.curve(natural)->spec.points[3], at);
    }

    void deletingABezierAnchorTakesItsControls()
    {
        checkUndoRedo(doc, [&] { editor.deletePoints(bezier, {3}); }, QStringLiteral("Delete 3 points"));
        QCOMPARE(int(doc.curve(bezier)->spec.points.size()), 4);
        QVERIFY(doc.solved(bezier));
        QVERIFY(!editor.deletePoints(bezier, {1}));  // a lone control cannot go
    }

    void nodeTypesAreOneStepAndFollowPointEdits()
    {
        using engine::NodeType;
        const auto nodes = [&] { return doc.curve(bezier)->spec.nodes; };
        checkUndoRedo(doc, [&] { editor.setNodeType(bezier, {3}, NodeType::Smooth); }, QStringLiteral("Make node 3 smooth"));
        QCOMPARE(engine::detectedNodeType(doc.curve(bezier)->spec, 3), NodeType::Smooth);  // the handles lined up
        // a handle stands for its node
        checkUndoRedo(doc, [&] { editor.setNodeType(bezier, {4}, NodeType::Symmetric); }, QStringLiteral("Make node 3 symmetric"));
        QCOMPARE(nodes(), (std::vector{NodeType::Corner, NodeType::Symmetric, NodeType::Corner}));
        // a point inserted on the first piece is a smooth node; the symmetric one moves on by three
        checkUndoRedo(doc, [&] { editor.insertPointOnCurve(bezier, 0, 0.5); }, QStringLiteral("Insert point on Curve 2"));
        QCOMPARE(nodes(), (std::vector{NodeType::Corner, NodeType::Smooth, NodeType::Symmetric, NodeType::Corner}));
        checkUndoRedo(doc, [&] { editor.deletePoints(bezier, {6}); }, QStringLiteral("Delete 3 points"));
        QCOMPARE(nodes(), (std::vector{NodeType::Corner, NodeType::Smooth, NodeType::Corner}));
        QVERIFY(!editor.setNodeType(natural, {2}, NodeType::Smooth));  // only Bézier curves have nodes
        // deleting a closed curve's first anchor keeps the others' types
        editor.setClosed(bezier, true);
        editor.setNodeType(bezier, {6}, NodeType::Symmetric);
        const std::vector<NodeType> closed = nodes();
        QCOMPARE(closed.size(), std::size_t(3));
        checkUndoRedo(doc, [&] { editor.deletePoints(bezier, {0}); }, QStringLiteral("Delete 3 points"));
        QCOMPARE(nodes(), (std::vector{closed[1], closed[2]}));
    }

    void tangentsAndPropertiesAreUndoable()
    {
        const CurveId h = editor.addCurve(makeCurve(CurveKind::Hermite, zigzag(4)));
        checkUndoRedo(doc, [&] { editor.moveTangent(h, 1, Vec3(0, 3, 0)); }, QStringLiteral("Set tangent 1"));
        checkUndoRedo(doc, [&] { editor.setClosed(natural, true); }, QStringLiteral("Close Curve 1"));
        checkUndoRedo(doc, [&] { editor.setParameterization(natural, engine::Parameterization::Chordal); },
                      QStringLiteral("Set parameterization to chordal"));
        editor.convertKind(natural, CurveKind::Cardinal);
        checkUndoRedo(doc, [&] { editor.setTension(natural, 0.5); }, QStringLiteral("Set tension to 0.50"));
        const CurveId open = editor.addCurve(CurveKind::Natural, zigzag(5));
        engine::EndCondition clamped{engine::EndCondition::Type::Clamped, Vec3(1, 0, 0), 0};
        checkUndoRedo(doc, [&] { editor.setEndCondition(open, true, clamped); }, QStringLiteral("Clamp end of Curve 4"));
        checkUndoRedo(doc, [&] { editor.reverse(open); }, QStringLiteral("Reverse Curve 4"));
        QSignalSpy changed(&doc, &Document::curveChanged);
        editor.setClosed(open, true);
        QVERIFY(changed.last().at(1).value<CurveChanges>().testFlag(CurveChange::Closed));
    }

    void convertingToBezierKeepsTheShapeExactly()
    {
        for (CurveKind kind : engine::allCurveKinds) {
            if (kind == CurveKind::Bezier)
                continue;
            const CurveId id = editor.addCurve(makeCurve(kind, zigzag(kind == CurveKind::Polynomial ? 4 : 8)));
            const engine::PiecewiseCurve before = *doc.solved(id);
            QVERIFY(editor.convertKind(id, CurveKind::Bezier));
            const int before_ = int(makeCurve(kind, zigzag(kind == CurveKind::Polynomial ? 4 : 8)).spec.points.size());
            QCOMPARE(doc.undoStack().text(doc.undoStack().index() - 1),
                     QStringLiteral("Convert %1 to Bézier (%2 → %3 points)").arg(doc.curve(id)->name).arg(before_).arg(doc.curve(id)->spec.points.size()));
            const engine::PiecewiseCurve* after = doc.solved(id);
            QVERIFY2(after, engine::kindName(kind).data());
            QCOMPARE(after->bezier(), before.bezier());
        }
    }

    void aConversionChangesOnlyWhatItMustAndSaysSo()
    {
        const CurveId id = editor.addCurve(makeCurve(CurveKind::Natural, zigzag(6)));
        QCOMPARE(doc.curve(id)->spec.parameterization, engine::Parameterization::Uniform);
        QVERIFY(editor.convertKind(id, CurveKind::CatmullRom));
        QCOMPARE(doc.curve(id)->spec.parameterization, engine::Parameterization::Uniform);  // the knots stay
        QCOMPARE(doc.curve(id)->spec.points, zigzag(6));
        QCOMPARE(doc.undoStack().text(doc.undoStack().index() - 1), QStringLiteral("Convert %1 to Catmull-Rom").arg(doc.curve(id)->name));
        editor.setParameterization(id, engine::Parameterization::Centripetal);
        editor.setClosed(id, true);
        QVERIFY(editor.convertKind(id, CurveKind::Natural));
        QVERIFY(editor.convertKind(id, CurveKind::CatmullRom));
        QCOMPARE(doc.curve(id)->spec.parameterization, engine::Parameterization::Centripetal);
        QVERIFY(doc.curve(id)->spec.closed);
        QVERIFY(editor.convertKind(id, CurveKind::Function));
        QCOMPARE(doc.undoStack().text(doc.undoStack().index() - 1), QStringLiteral("Convert %1 to Function spline (opened)").arg(doc.curve(id)->name));
        QVERIFY(editor.convertKind(id, CurveKind::Hermite));
        QCOMPARE(doc.undoStack().text(doc.undoStack().index() - 1),
                 QStringLiteral("Convert %1 to Hermite (tangents from the curve)").arg(doc.curve(id)->name));
    }

    void convertingFromBezierUsesTheAnchors()
    {
        QVERIFY(editor.convertKind(bezier, CurveKind::CatmullRom));
        const auto& points = doc.curve(bezier)->spec.points;
        QCOMPARE(int(points.size()), 3);
        QCOMPARE(points[1], zigzag(7)[3]);
    }

    void closingAndOpeningABezierKeepsItsStructure()
    {
        QVERIFY(editor.setClosed(bezier, true));
        QCOMPARE(int(doc.curve(bezier)->spec.points.size()), 9);
        QVERIFY(doc.solved(bezier));
        QVERIFY(editor.setClosed(bezier, false));
        QCOMPARE(int(doc.curve(bezier)->spec.points.size()), 10);
        QVERIFY(doc.solved(bezier));
    }

    void lockedCurvesRefuseGeometryEdits()
    {
        editor.setLocked(natural, true);
        const int count = doc.undoStack().count();
        QVERIFY(!editor.movePoints(natural, {0}, {Vec3(9, 9, 0)}));
        QVERIFY(!editor.appendPoint(natural, Vec3(9, 9, 0)));
        QVERIFY(!editor.deletePoints(natural, {0}));
        QVERIFY(!editor.convertKind(natural, CurveKind::Bezier));
        QVERIFY(!editor.setTension(natural, 0.2));
        QCOMPARE(doc.undoStack().count(), count);
        QVERIFY(editor.setLocked(natural, false));  // the lock itself stays editable
    }

    void anUnsolvableEditIsKeptAndExplained()
    {
        const CurveId f = editor.addCurve(makeCurve(CurveKind::Function, zigzag(5)));
        QVERIFY(editor.movePoints(f, {2}, {Vec3(-5, 0, 0)}));  // x no longer increases
        QVERIFY(!doc.solved(f));
        QCOMPARE(QString::fromStdString(doc.problem(f)->describe()), QStringLiteral("points[2]: x must increase (x[1] = 10, x[2] = -5)"));
        doc.undoStack().undo();
        QVERIFY(doc.solved(f));
    }
};

QTEST_GUILESS_MAIN(Commands)
#include "tst_commands.moc"
