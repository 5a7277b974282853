// The window keeps its promises to a new user (issue 9): opening a document resets the selection
// and every panel; Escape during a drag leaves the undo stack exactly as it was, redo included,
// and no shortcut edits the curve under a drag; a locked curve says why it does not move and
// keeps its stroke fields read-only.

#include "app/main_window.h"
#include "app/panels/equations_panel.h"
#include "app/panels/points_panel.h"
#include "app/panels/properties_panel.h"
#include "engine/analysis.h"
#include "support/gui_support.h"
#include "view/curve_path_item.h"
#include "view/curve_scene.h"

#include <QLabel>
#include <QDockWidget>
#include <QFile>
#include <QFileInfo>
#include <QMenu>
#include <QPushButton>
#include <QDoubleSpinBox>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTableView>
#include <QTemporaryDir>
#include <QRegularExpression>
#include <QTest>
#include <QTextBrowser>
#include <QUndoView>
#include <QTimer>

using namespace curves;
using curves::test::drag;
using curves::test::send;
using curves::test::toViewport;
using engine::Vec3;

class WindowConsistency final : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<app::MainWindow> window;
    QWidget* viewport() const { return window->canvas()->viewport(); }
    QAction* action(const char* name) const { return window->findChild<QAction*>(QLatin1String(name)); }
    const model::CurveData& curve(int row) const { return window->document().curveAt(row); }
    QUndoStack& stack() const { return window->document().undoStack(); }

    void open(const QString& name) { QVERIFY(curves::test::openExample(*window, name)); }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void init() { QVERIFY(window = curves::test::shownWindow()); }

    void cleanup() { curves::test::closeWindow(window); }

    void openingAnotherFileResetsTheSelectionAndThePointsTable()
    {
        open(QStringLiteral("closed-natural.curves"));
        QTableView* table = window->pointsPanel()->table();
        window->selection().selectPoints({2});
        QCOMPARE(table->selectionModel()->selectedRows().size(), 1);
        open(QStringLiteral("chapter-catmull-rom.curves"));
        QCOMPARE(window->selection().currentCurve(), curve(0).id);
        QVERIFY(window->selection().points().empty());
        QCOMPARE(table->model()->rowCount(), int(curve(0).spec.points.size()));
        QVERIFY(table->selectionModel()->selectedRows().isEmpty());
        // the same through File > Examples
        window->selection().selectPoints({1});
        QMenu* examples = window->findChild<QMenu*>(QStringLiteral("menuExamples"));
        QVERIFY(examples && !examples->actions().isEmpty());
        examples->actions().front()->trigger();
        QVERIFY(window->document().curveCount() > 0);
        QCOMPARE(window->selection().currentCurve(), curve(0).id);
        QVERIFY(window->selection().points().empty());
        QCOMPARE(table->model()->rowCount(), int(curve(0).spec.points.size()));
    }

    void escapeDuringADragKeepsTheRedoHistory()
    {
        open(QStringLiteral("closed-natural.curves"));
        const QPoint from = toViewport(*window, curve(0).spec.points[2]);
        drag(viewport(), from, from + QPoint(30, 10));
        stack().undo();
        QVERIFY(stack().canRedo());
        const int count = stack().count(), index = stack().index();
        const Vec3 start = curve(0).spec.points[3];
        const QPoint grab = toViewport(*window, start);
        drag(viewport(), grab, grab + QPoint(40, 40), 5, false);
        QVERIFY(curve(0).spec.points[3] != start);
        QTest::keyClick(viewport(), Qt::Key_Escape);
        send(viewport(), QEvent::MouseButtonRelease, grab + QPoint(40, 40), Qt::LeftButton, Qt::NoButton);
        QCOMPARE(curve(0).spec.points[3], start);
        QCOMPARE(stack().count(), count);
        QCOMPARE(stack().index(), index);
        QVERIFY(stack().canRedo());
        QVERIFY(!window->isWindowModified());
    }

    void noShortcutEditsTheCurveDuringADrag()
    {
        open(QStringLiteral("closed-natural.curves"));
        window->editor().setPointCoordinates(curve(0).id, 0, Vec3(1, 1, 0));
        window->canvas()->setFocus();
        const QPoint grab = toViewport(*window, curve(0).spec.points[3]);
        drag(viewport(), grab, grab + QPoint(20, 0), 3, false);
        const std::size_t points = curve(0).spec.points.size();
        QTest::keyClick(window->canvas(), Qt::Key_Z, Qt::ControlModifier);
        QTest::keyClick(window->canvas(), Qt::Key_Delete);
        QCOMPARE(stack().index(), 1);  // the earlier edit is not undone under the drag
        QCOMPARE(curve(0).spec.points.size(), points);
        send(viewport(), QEvent::MouseButtonRelease, grab + QPoint(20, 0), Qt::LeftButton, Qt::NoButton);
        QCOMPARE(stack().count(), 2);
        // shortcuts need an active window; under the sanitizers it loses activation during a drag
        // (not understood yet, see the session note), so it is asked for again
        window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window.get(), 30000));
        QTest::keyClick(window->canvas(), Qt::Key_Z, Qt::ControlModifier);  // after it, shortcuts work again
        QCOMPARE(stack().index(), 1);
    }

    void saveAsHasItsShortcutAndTheShortcutWorks()
    {
        const QKeySequence key(Qt::CTRL | Qt::SHIFT | Qt::Key_S);
        QVERIFY(action("actionSaveAs")->shortcuts().contains(key));
        bool asked = false;
        QTimer::singleShot(0, [&asked] {
            if (QWidget* dialog = QApplication::activeModalWidget()) {
                asked = dialog->windowTitle() == QStringLiteral("Save Project As");
                dialog->close();
            }
        });
        window->canvas()->setFocus();
        QTest::keyClick(window->canvas(), Qt::Key_S, Qt::ControlModifier | Qt::ShiftModifier);
        QVERIFY(asked);
    }

    void everyShortcutIsUniqueAndNamedInItsToolTip()
    {
        QHash<QString, QString> owner;
        for (const QAction* a : window->findChildren<QAction*>()) {
            for (const QKeySequence& k : a->shortcuts()) {
                const QString key = k.toString(QKeySequence::PortableText);
                QVERIFY2(!owner.contains(key), qPrintable(key + QStringLiteral(": ") + owner.value(key) + QStringLiteral(" and ") + a->objectName()));
                owner.insert(key, a->objectName());
            }
            if (!a->shortcut().isEmpty())
                QVERIFY2(a->toolTip().endsWith(QStringLiteral("(%1)").arg(a->shortcut().toString(QKeySequence::NativeText))),
                         qPrintable(a->objectName() + QStringLiteral(": ") + a->toolTip()));
        }
        for (const char* name : {"actionNew", "actionSave", "actionUndo", "actionRedo", "actionZoomToFit", "actionGrid"})
            QVERIFY2(!action(name)->shortcuts().isEmpty(), name);
        // undo and redo are named after the step they would take
        window->editor().setPointCoordinates(window->document().curveCount() ? curve(0).id : model::CurveId{}, 0, Vec3(1, 1, 0));
        window->editor().addCurve(engine::CurveKind::Natural, {Vec3(0, 0, 0), Vec3(1, 1, 0)});
        QCOMPARE(action("actionUndo")->text(), QStringLiteral("&Undo Add Curve 1"));
        QVERIFY(action("actionUndo")->isEnabled());
        QVERIFY(!action("actionRedo")->isEnabled());
        action("actionUndo")->trigger();
        QCOMPARE(window->document().curveCount(), 0);
        QVERIFY(action("actionRedo")->toolTip().startsWith(QStringLiteral("Redo Add Curve 1 (")));
    }

    void theCombHasAnAutomaticScaleAndTheMenuChangesIt()
    {
        open(QStringLiteral("cardinal-tension.curves"));
        action("actionCurvatureComb")->setChecked(true);
        QVERIFY(action("actionCombScaleAutomatic")->isChecked());
        auto longest = [this] {
            double k = 0.0;
            for (const model::CurveData& c : window->document().project().curves)
                if (const view::CurvePathItem* item = window->scene()->itemOf(c.id))
                    k = std::max(k, item->combMaxCurvature());
            return k * window->scene()->combScale();  // in scene units
        };
        const QWidget* vp = viewport();
        auto viewSide = [&] { return std::min(vp->width(), vp->height()) / window->canvas()->zoom(); };
        QVERIFY(std::abs(longest() / viewSide() - view::CurveScene::combViewFraction) < 1e-9);
        window->canvas()->zoomAt(vp->rect().center(), 3.0);  // zoomed in, the needles keep their share of the view
        QVERIFY(std::abs(longest() / viewSide() - view::CurveScene::combViewFraction) < 1e-9);
        const double automatic = window->scene()->combScale();
        action("actionCombLonger")->trigger();
        QCOMPARE(window->scene()->combScale(), automatic * 1.5);
        QVERIFY(!action("actionCombScaleAutomatic")->isChecked());
        window->canvas()->zoomAt(vp->rect().center(), 0.5);  // a fixed scale stays fixed
        QCOMPARE(window->scene()->combScale(), automatic * 1.5);
        action("actionCombShorter")->trigger();
        QCOMPARE(window->scene()->combScale(), automatic);
        action("actionCombScaleAutomatic")->trigger();
        QVERIFY(action("actionCombScaleAutomatic")->isChecked());
        QVERIFY(std::abs(longest() / viewSide() - view::CurveScene::combViewFraction) < 1e-9);
        action("actionCurvatureComb")->setChecked(false);
        QVERIFY(!action("actionCombLonger")->isEnabled());
    }

    void aNewCurveSaysWhatToDoNotThatItIsBroken()
    {
        window->findChild<QAction*>(QStringLiteral("actionNew_catmull-rom"))->trigger();
        auto* status = window->findChild<QLabel*>(QStringLiteral("statusDiagnostics"));
        QCOMPARE(status->text(), QStringLiteral("Click on the canvas to place points: this curve needs at least 2."));
        QVERIFY(!status->property("invalid").toBool());
        QVERIFY(!window->propertiesPanel()->diagnostics()->text().contains(QStringLiteral("Cannot be drawn")));
        QVERIFY(window->propertiesPanel()->diagnostics()->text().startsWith(QStringLiteral("Click on the canvas to place points")));
        QTest::mouseClick(viewport(), Qt::LeftButton, {}, QPoint(200, 200));
        QCOMPARE(status->text(), QStringLiteral("Click to place more points: this curve needs at least 2, it has 1."));
        QTest::mouseClick(viewport(), Qt::LeftButton, {}, QPoint(300, 250));
        QVERIFY(status->text().isEmpty());
        // a real error is still one
        window->editor().movePoints(curve(0).id, {1}, {curve(0).spec.points[0]});
        window->editor().setParameterization(curve(0).id, engine::Parameterization::Chordal);
        QVERIFY(status->property("invalid").toBool());
        QVERIFY(status->text().contains(QStringLiteral("cannot be drawn")));
    }

    void lengthAndBoundsFollowADragAndTheFormIsNotRebuilt()
    {
        open(QStringLiteral("closed-natural.curves"));
        auto* length = window->propertiesPanel()->findChild<QLabel*>(QStringLiteral("length"));
        auto* bounds = window->propertiesPanel()->findChild<QLabel*>(QStringLiteral("bounds"));
        QVERIFY(length && bounds);
        struct StyleChanges final : QObject {
            int count = 0;
            bool eventFilter(QObject*, QEvent* e) override
            {
                count += e->type() == QEvent::StyleChange ? 1 : 0;
                return false;
            }
        } styles;
        for (QWidget* w : window->propertiesPanel()->findChildren<QWidget*>())
            w->installEventFilter(&styles);
        const QPoint from = toViewport(*window, curve(0).spec.points[1]);
        drag(viewport(), from, from + QPoint(80, 60), 6, false);  // no waiting: no timer may help
        const engine::PiecewiseCurve& solved = *window->document().solved(curve(0).id);
        const QString unit = model::unitsName(window->document().project().units);
        QCOMPARE(length->text(), QStringLiteral("%1 %2").arg(QString::number(engine::arcLength(solved), 'g', 8), unit));
        QVERIFY(bounds->text().startsWith(QStringLiteral("x %1 … ").arg(QString::number(engine::boundingBox(solved).min.x(), 'g', 8))));
        QCOMPARE(styles.count, 0);
        send(viewport(), QEvent::MouseButtonRelease, from + QPoint(80, 60), Qt::LeftButton, Qt::NoButton);
    }

    void thePointsTableShowsEveryNumberWhole()
    {
        open(QStringLiteral("chapter-hermite.curves"));  // four columns: x, y and the tangent's
        QTableView* table = window->pointsPanel()->table();
        window->editor().setPointCoordinates(curve(0).id, 1, Vec3(-1234.5678, 0.0001234567, 0));
        window->editor().moveTangent(curve(0).id, 0, Vec3(2.0 / 3.0, -98765.4321, 0));
        window->editor().setDimension(curve(0).id, 3);  // six columns now
        window->editor().setPointCoordinates(curve(0).id, 0, Vec3(1, 1, -0.333333333));
        QTest::qWait(20);
        QCOMPARE(table->model()->columnCount(), 6);
        for (int c = 0; c < table->model()->columnCount(); ++c)
            for (int r = 0; r < table->model()->rowCount(); ++r) {
                const QString text = table->model()->index(r, c).data().toString();
                QVERIFY2(table->fontMetrics().horizontalAdvance(text) + 8 <= table->columnWidth(c),
                         qPrintable(QStringLiteral("%1 in a column %2 pixels wide").arg(text).arg(table->columnWidth(c))));
            }
        auto* dock = window->findChild<QDockWidget*>(QStringLiteral("pointsDock"));
        QVERIFY2(dock->width() >= window->pointsPanel()->neededWidth(),
                 qPrintable(QStringLiteral("%1 < %2").arg(dock->width()).arg(window->pointsPanel()->neededWidth())));
    }

    void openingDocumentsLeavesTheLayoutAlone()
    {
        // a 3-D curve shows three slope fields and three columns: the most a file asks for
        QTemporaryDir dir;
        const QString spatial = dir.filePath(QStringLiteral("spatial.curves"));
        open(QStringLiteral("closed-natural.curves"));
        window->editor().setClosed(curve(0).id, false);
        window->editor().setDimension(curve(0).id, 3);
        window->editor().setEndCondition(curve(0).id, false, {engine::EndCondition::Type::Clamped, Vec3(1, 2, 3), 0});
        QVERIFY(window->saveTo(spatial));
        open(QStringLiteral("chapter-function-spline.curves"));  // one slope field, two columns
        QTest::qWait(50);
        auto* curvesDock = window->findChild<QDockWidget*>(QStringLiteral("curvesDock"));
        auto* pointsDock = window->findChild<QDockWidget*>(QStringLiteral("pointsDock"));
        const QSize left = curvesDock->size(), right = pointsDock->size(), canvas = window->canvas()->size();
        const int least = window->propertiesPanel()->minimumSizeHint().width();  // what would push the dock wider
        for (const QString& name : {QStringLiteral("chapter-hermite.curves"), spatial, QStringLiteral("bspline-outline.curves"),
                                    QStringLiteral("chapter-function-spline.curves"), spatial}) {
            QVERIFY(window->openFile(name.startsWith(QLatin1Char('/')) ? name : curves::test::examplesDir + name));
            QTest::qWait(50);
            QCOMPARE(window->propertiesPanel()->minimumSizeHint().width(), least);
            QCOMPARE(curvesDock->size(), left);
            QCOMPARE(pointsDock->size(), right);
            QCOMPARE(window->canvas()->size(), canvas);
        }
    }

    void convertingKeepsTheKnotsAndTheHistorySaysWhatChanged()
    {
        open(QStringLiteral("cardinal-tension.curves"));
        QCOMPARE(curve(0).spec.parameterization, engine::Parameterization::Uniform);
        QMenu* kinds = window->findChild<QMenu*>(QStringLiteral("menuKind"));
        auto kindAction = [kinds](engine::CurveKind kind) {
            for (QAction* a : kinds->actions())
                if (a->data().toInt() == int(kind))
                    return a;
            return static_cast<QAction*>(nullptr);
        };
        kindAction(engine::CurveKind::CatmullRom)->trigger();
        QCOMPARE(curve(0).spec.kind, engine::CurveKind::CatmullRom);
        QCOMPARE(curve(0).spec.parameterization, engine::Parameterization::Uniform);
        kindAction(engine::CurveKind::Bezier)->trigger();
        auto* history = window->findChild<QUndoView*>();
        QVERIFY(history);
        const QString last = history->model()->index(history->model()->rowCount() - 1, 0).data().toString();
        QCOMPARE(last, QStringLiteral("Convert %1 to Bézier (6 → 16 points)").arg(curve(0).name));
    }

    void aBundledExampleOpensAsAnUntitledCopy()
    {
        const QString path = curves::test::examplesDir + QStringLiteral("chapter-cubic.curves");
        QFile file(path);
        QVERIFY(file.open(QIODevice::ReadOnly));
        const QByteArray before = file.readAll();
        file.close();
        open(QStringLiteral("chapter-cubic.curves"));
        QVERIFY(window->filePath().isEmpty());
        QVERIFY(window->windowTitle().startsWith(QStringLiteral("chapter-cubic.curves")));
        window->editor().setPointCoordinates(curve(0).id, 0, Vec3(-3, 2, 0));
        bool asked = false;
        QTimer::singleShot(0, [&asked] {
            if (QWidget* dialog = QApplication::activeModalWidget()) {
                asked = dialog->windowTitle() == QStringLiteral("Save Project As");
                dialog->close();
            }
        });
        action("actionSave")->trigger();
        QVERIFY(asked);
        QVERIFY(file.open(QIODevice::ReadOnly));
        QCOMPARE(file.readAll(), before);
        // a copy elsewhere is the user's own file
        QTemporaryDir dir;
        const QString mine = dir.filePath(QStringLiteral("mine.curves"));
        QVERIFY(QFile::copy(path, mine));
        QVERIFY(window->openFile(mine));
        QCOMPARE(window->filePath(), QFileInfo(mine).absoluteFilePath());
    }

    void equationLabelsAreRoundedDuringADrag()
    {
        open(QStringLiteral("chapter-function-spline.curves"));
        const QPoint from = toViewport(*window, curve(0).spec.points[1]);
        drag(viewport(), from, from + QPoint(7, 3), 3, false);
        QTest::qWait(80);  // the panel refreshes from a short timer
        send(viewport(), QEvent::MouseButtonRelease, from + QPoint(7, 3), Qt::LeftButton, Qt::NoButton);
        const QString text = window->equationsPanel()->browser()->toPlainText();
        // the numbers in the row labels, "f1(2.01478) = 2.00651", "C1 at x = 2.01478"
        const QRegularExpression labelled(QStringLiteral("(?:f\\d+\\(|= |x = )(-?[0-9.e+-]+)"));
        int seen = 0;
        for (auto it = labelled.globalMatch(text); it.hasNext(); ++seen) {
            const QString number = it.next().captured(1);
            QString digits = number.section(QLatin1Char('e'), 0, 0);
            digits.remove(QLatin1Char('-')).remove(QLatin1Char('.'));
            while (digits.startsWith(QLatin1Char('0')))
                digits.remove(0, 1);
            QVERIFY2(digits.size() <= 6, qPrintable(number));
        }
        QVERIFY(seen >= 8);
    }

    void aMissingCommaIsExplainedWhereItIs()
    {
        const QString bad = QStringLiteral(CURVES_TEST_DATA "/bad/missing-comma.curves");
        QString shown;
        curves::test::answerNextMessageBox(QMessageBox::Ok, &shown);
        QVERIFY(!window->openFile(bad));
        QCOMPARE(shown, bad + QStringLiteral(": line 5, column 76: expected ',' or '}' after the value of \"points\" (curves[0].points)"));
    }

    void aLockedCurveSaysWhyItDoesNotMoveAndItsStrokeIsReadOnly()
    {
        open(QStringLiteral("chapter-catmull-rom.curves"));
        window->editor().setLocked(curve(0).id, true);
        const QPoint from = toViewport(*window, curve(0).spec.points[1]);
        drag(viewport(), from, from + QPoint(40, 40), 4, false);
        QCOMPARE(viewport()->cursor().shape(), Qt::ForbiddenCursor);
        QVERIFY(window->statusBar()->currentMessage().contains(QStringLiteral("locked")));
        send(viewport(), QEvent::MouseButtonRelease, from + QPoint(40, 40), Qt::LeftButton, Qt::NoButton);
        QVERIFY(viewport()->cursor().shape() != Qt::ForbiddenCursor);
        auto* width = window->propertiesPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("strokeWidth"));
        auto* color = window->propertiesPanel()->findChild<QPushButton*>(QStringLiteral("strokeColor"));
        QVERIFY(width && color);
        QVERIFY(!width->isEnabled());
        QVERIFY(!color->isEnabled());
        model::CurveStyle style = curve(0).style;
        style.width = 2.0;
        QVERIFY(!window->editor().setStyle(curve(0).id, style));
        window->editor().setLocked(curve(0).id, false);
        QVERIFY(width->isEnabled());
    }
};

QTEST_MAIN(WindowConsistency)
#include "tst_window_consistency.moc"
