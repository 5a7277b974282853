// The panels' item models: they pass QAbstractItemModelTester through every kind of document
// change, show what the document holds, and route every edit through the undo stack.

#include "model/curve_list_model.h"
#include "model/point_table_model.h"
#include "support/model_support.h"

#include <QAbstractItemModelTester>
#include <QSignalSpy>

using namespace curves;
using namespace curves::model;
using engine::CurveKind;
using engine::Vec3;

class ItemModels final : public QObject {
    Q_OBJECT

private:
    Document doc;
    Editor editor{doc};

private slots:
    void init()
    {
        Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::Natural, curves::test::zigzag(5), QStringLiteral("A")));
        p.curves.push_back(curves::test::makeCurve(CurveKind::Hermite, curves::test::zigzag(3), QStringLiteral("B")));
        doc.reset(p);
    }

    void curveListFollowsTheDocument()
    {
        CurveListModel model(doc, editor);
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        QCOMPARE(model.rowCount(), 2);
        QCOMPARE(model.data(model.index(0), Qt::DisplayRole).toString(), QStringLiteral("A"));
        QCOMPARE(model.data(model.index(1), CurveListModel::KindRole).toString(), QStringLiteral("Hermite"));
        editor.addCurve(CurveKind::Bezier, curves::test::zigzag(4));
        QCOMPARE(model.rowCount(), 3);
        editor.moveCurve(doc.curveAt(2).id, 0);
        QCOMPARE(model.data(model.index(0), Qt::DisplayRole).toString(), QStringLiteral("Curve 3"));
        editor.removeCurves({doc.curveAt(1).id});
        QCOMPARE(model.rowCount(), 2);
        doc.undoStack().undo();
        doc.undoStack().undo();
        QCOMPARE(model.data(model.index(2), Qt::DisplayRole).toString(), QStringLiteral("Curve 3"));
        doc.reset({});
        QCOMPARE(model.rowCount(), 0);
    }

    void curveListEditsGoThroughTheUndoStack()
    {
        CurveListModel model(doc, editor);
        QVERIFY(model.setData(model.index(0), QStringLiteral("Renamed"), Qt::EditRole));
        QVERIFY(model.setData(model.index(0), false, CurveListModel::VisibleRole));
        QVERIFY(model.setData(model.index(1), true, CurveListModel::LockedRole));
        QVERIFY(!model.setData(model.index(1), QColor(Qt::green), CurveListModel::ColorRole));  // locked
        QVERIFY(model.setData(model.index(0), QColor(Qt::green), CurveListModel::ColorRole));
        QCOMPARE(doc.undoStack().count(), 4);
        QCOMPARE(doc.curveAt(0).name, QStringLiteral("Renamed"));
        QVERIFY(!doc.curveAt(0).visible);
        doc.undoStack().undo();
        QCOMPARE(model.data(model.index(0), CurveListModel::ColorRole).value<QColor>(), CurveStyle().color);
    }

    void curveListShowsWhyACurveCannotBeDrawn()
    {
        CurveListModel model(doc, editor);
        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        editor.deletePoints(doc.curveAt(0).id, {0, 1, 2, 3});
        QVERIFY(changed.count() > 0);
        // too few points is a curve being placed, not an error: a hint, no problem
        QCOMPARE(model.data(model.index(0), CurveListModel::ProblemRole).toString(), QString());
        QCOMPARE(model.data(model.index(0), Qt::ToolTipRole).toString(),
                 QStringLiteral("Click to place more points: this curve needs at least 2, it has 1."));
        editor.appendPoint(doc.curveAt(0).id, doc.curveAt(0).spec.points[0]);  // a repeated point
        editor.setParameterization(doc.curveAt(0).id, engine::Parameterization::Chordal);
        QVERIFY(model.data(model.index(0), CurveListModel::ProblemRole).toString().startsWith(QStringLiteral("points[1]")));
    }

    void pointTableFollowsTheCurve()
    {
        PointTableModel model(doc, editor);
        QAbstractItemModelTester tester(&model, QAbstractItemModelTester::FailureReportingMode::QtTest);
        const CurveId a = doc.curveAt(0).id, b = doc.curveAt(1).id;
        model.setCurve(a);
        QCOMPARE(model.rowCount(), 5);
        QCOMPARE(model.columnCount(), 2);
        QCOMPARE(model.headerData(1, Qt::Horizontal, Qt::DisplayRole).toString(), QStringLiteral("y"));
        QCOMPARE(model.headerData(3, Qt::Vertical, Qt::DisplayRole).toInt(), 3);
        QCOMPARE(model.data(model.index(2, 0), Qt::EditRole).toDouble(), 20.0);
        editor.appendPoint(a, Vec3(60, 1, 0));
        QCOMPARE(model.rowCount(), 6);
        editor.deletePoints(a, {0, 2});
        QCOMPARE(model.rowCount(), 4);
        QSignalSpy changed(&model, &QAbstractItemModel::dataChanged);
        editor.movePoints(a, {1}, {Vec3(7, 8, 0)});
        QCOMPARE(changed.count(), 1);
        QCOMPARE(changed.first().at(0).toModelIndex().row(), 1);
        model.setCurve(b);  // Hermite: x, y and the tangent's
        QCOMPARE(model.columnCount(), 4);
        QCOMPARE(model.headerData(2, Qt::Horizontal, Qt::DisplayRole).toString(), QStringLiteral("mx"));
        editor.convertKind(b, CurveKind::Bezier);
        QCOMPARE(model.columnCount(), 2);
        editor.removeCurves({b});
        QCOMPARE(model.rowCount(), 0);
    }

    void pointTableEditsGoThroughTheUndoStack()
    {
        PointTableModel model(doc, editor);
        const CurveId b = doc.curveAt(1).id;
        model.setCurve(b);
        QVERIFY(model.setData(model.index(1, 1), 42.5, Qt::EditRole));
        QVERIFY(model.setData(model.index(1, 3), -2.0, Qt::EditRole));
        QVERIFY(!model.setData(model.index(1, 0), QStringLiteral("abc"), Qt::EditRole));
        QCOMPARE(doc.undoStack().count(), 2);
        QCOMPARE(doc.curve(b)->spec.points[1].y(), 42.5);
        QCOMPARE(doc.curve(b)->spec.tangents[1].y(), -2.0);
        QCOMPARE(doc.undoStack().text(0), QStringLiteral("Set point 1"));
        editor.setLocked(b, true);
        QVERIFY(!(model.flags(model.index(0, 0)) & Qt::ItemIsEditable));
    }
};

QTEST_GUILESS_MAIN(ItemModels)
#include "tst_item_models.moc"
