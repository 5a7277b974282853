// The designer window driven as a user would, offscreen, through the real widgets: dragging a
// point is one undo step and Escape cancels it; undo and redo by shortcut; rubber band then
// Delete; double-click inserts a point on the curve; the Add tool appends; tension through the
// Properties panel (a slider drag is one step); an edit in the Points table; the save prompt on
// close; a bad file shows its message and keeps the document; the Equations panel shows the
// chapter's system; zoom keeps the point under the cursor and Zoom to Fit shows everything.

#include "app/export_dialog.h"
#include "app/main_window.h"
#include "app/print_drawing.h"
#include "app/panels/equations_panel.h"
#include "app/panels/points_panel.h"
#include "app/panels/properties_panel.h"
#include "engine/conversion.h"
#include "io/project_file.h"
#include "support/bad_files.h"
#include "support/gui_support.h"
#include "support/printed_page.h"
#include "view/curve_scene.h"
#include "view/curve_view.h"
#include "view/scene_coordinates.h"

#include <QAbstractButton>
#include <QApplication>
#include <QCheckBox>
#include <QComboBox>
#include <QScopeGuard>
#include <QDoubleSpinBox>
#include <QLabel>
#include <QMessageBox>
#include <QMenu>
#include <QMimeData>
#include <QSettings>
#include <QPrintPreviewDialog>
#include <QPrinter>
#include <QProcess>
#include <QToolBar>
#include <QSlider>
#include <QStandardPaths>
#include <QTableView>
#include <QTemporaryDir>
#include <QTest>
#include <QTextBrowser>
#include <QTimer>

using namespace curves;
using engine::Vec3;

using curves::test::answerNextMessageBox;
using curves::test::drag;
using curves::test::send;
using curves::test::toViewport;
const QString examples = curves::test::examplesDir;

class MainWindowTest final : public QObject {
    Q_OBJECT

private:
    std::unique_ptr<app::MainWindow> window;
    QWidget* viewport() const { return window->canvas()->viewport(); }
    QAction* action(const char* name) const { return window->findChild<QAction*>(QLatin1String(name)); }
    const model::CurveData& curve(int row) const { return window->document().curveAt(row); }

    void open(const QString& name) { QVERIFY(curves::test::openExample(*window, name)); }

private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void init() { QVERIFY(window = curves::test::shownWindow()); }

    void cleanup() { curves::test::closeWindow(window); }

    void draggingAPointIsOneUndoStepAndFollowsTheMouse()
    {
        open(QStringLiteral("closed-natural.curves"));
        const Vec3 start = curve(0).spec.points[2];
        const QPoint from = toViewport(*window, start);
        drag(viewport(), from, from + QPoint(60, -40));
        const double zoom = window->canvas()->zoom();
        const Vec3 moved = curve(0).spec.points[2];
        QVERIFY(std::abs(moved.x() - (start.x() + 60 / zoom)) < 1.5 / zoom);
        QVERIFY(std::abs(moved.y() - (start.y() + 40 / zoom)) < 1.5 / zoom);
        QCOMPARE(window->document().undoStack().count(), 1);
        QCOMPARE(window->document().undoStack().text(0), QStringLiteral("Move point 2"));
        QVERIFY(window->isWindowModified());
    }

    void escapeCancelsADragWithoutAnUndoStep()
    {
        open(QStringLiteral("closed-natural.curves"));
        const Vec3 start = curve(0).spec.points[3];
        const QPoint from = toViewport(*window, start);
        drag(viewport(), from, from + QPoint(50, 50), 5, false);
        QVERIFY(curve(0).spec.points[3] != start);
        QTest::keyClick(viewport(), Qt::Key_Escape);
        send(viewport(), QEvent::MouseButtonRelease, from + QPoint(50, 50), Qt::LeftButton, Qt::NoButton);
        QCOMPARE(curve(0).spec.points[3], start);
        QCOMPARE(window->document().undoStack().count(), 0);
    }

    void undoAndRedoByShortcut()
    {
        open(QStringLiteral("closed-natural.curves"));
        const Vec3 start = curve(0).spec.points[2];
        const QPoint from = toViewport(*window, start);
        drag(viewport(), from, from + QPoint(30, 0));
        const Vec3 moved = curve(0).spec.points[2];
        // shortcuts need an active window; under the sanitizers it loses activation during a drag
        // (not understood yet, see the session note), so it is asked for again
        window->activateWindow();
        QVERIFY(QTest::qWaitForWindowActive(window.get(), 30000));
        QTest::keyClick(viewport(), Qt::Key_Z, Qt::ControlModifier);
        QCOMPARE(curve(0).spec.points[2], start);
        QTest::keyClick(viewport(), Qt::Key_Z, Qt::ControlModifier | Qt::ShiftModifier);
        QCOMPARE(curve(0).spec.points[2], moved);
    }

    void rubberBandSelectsThenDeleteRemoves()
    {
        open(QStringLiteral("cardinal-tension.curves"));
        window->selection().setCurrentCurve(curve(1).id);
        // a band around points 1 and 2 of the middle curve: (20, 30) and (40, 5)
        const QPoint a = toViewport(*window, Vec3(15, 36, 0)), b = toViewport(*window, Vec3(45, 1, 0));
        drag(viewport(), a, b);
        QCOMPARE(window->selection().points(), (std::vector<int>{1, 2}));
        QTest::keyClick(viewport(), Qt::Key_Delete);
        QCOMPARE(int(curve(1).spec.points.size()), 4);
        QCOMPARE(window->document().undoStack().count(), 1);
        QCOMPARE(window->document().undoStack().text(0), QStringLiteral("Delete 2 points"));
    }

    void doubleClickInsertsAPointOnTheCurve()
    {
        open(QStringLiteral("chapter-catmull-rom.curves"));
        const Vec3 on = window->document().solved(curve(0).id)->point(1, 0.5);
        QTest::mouseDClick(viewport(), Qt::LeftButton, {}, toViewport(*window, on));
        QCOMPARE(int(curve(0).spec.points.size()), 5);
        QVERIFY((curve(0).spec.points[2] - on).norm() < 0.05);
        QCOMPARE(window->selection().points(), std::vector<int>{2});
    }

    void theAddToolAppendsPointsWhereClicked()
    {
        open(QStringLiteral("chapter-catmull-rom.curves"));
        action("actionAddTool")->trigger();
        const Vec3 target(6, 1, 0);
        QTest::mouseClick(viewport(), Qt::LeftButton, {}, toViewport(*window, target));
        QCOMPARE(int(curve(0).spec.points.size()), 5);
        QVERIFY((curve(0).spec.points[4] - target).norm() < 2.0 / window->canvas()->zoom());
        // a new curve from the Curve menu collects the next clicks
        window->findChild<QAction*>(QStringLiteral("actionNew_bezier"))->trigger();
        QCOMPARE(window->document().curveCount(), 2);
        QTest::mouseClick(viewport(), Qt::LeftButton, {}, toViewport(*window, Vec3(0, 0, 0)));
        QTest::mouseClick(viewport(), Qt::LeftButton, {}, toViewport(*window, Vec3(3, 2, 0)));
        QCOMPARE(int(curve(1).spec.points.size()), 4);  // anchor, two controls, anchor
        QVERIFY(window->document().solved(curve(1).id));
    }

    void tensionThroughThePropertiesPanelIsOneStepPerDrag()
    {
        open(QStringLiteral("cardinal-tension.curves"));
        window->selection().setCurrentCurve(curve(1).id);
        QSlider* slider = window->propertiesPanel()->tensionSlider();
        QVERIFY(slider->isEnabled());
        slider->setSliderDown(true);
        for (int v = 5; v <= 60; v += 5)
            slider->setValue(v);
        slider->setSliderDown(false);
        QCOMPARE(curve(1).spec.tension, 0.6);
        QCOMPARE(window->document().undoStack().count(), 1);
        QCOMPARE(window->document().undoStack().text(0), QStringLiteral("Set tension to 0.60"));
        QDoubleSpinBox* spin = window->propertiesPanel()->tensionSpin();
        QCOMPARE(spin->value(), 0.6);
        spin->setValue(-0.25);
        QCOMPARE(curve(1).spec.tension, -0.25);
        QCOMPARE(window->document().undoStack().count(), 2);
    }

    // A Hobby spline's tension is the selected points' and its curls sit in the start and end
    // rows; each edit is one undo step.
    void hobbyTensionsAndCurlsThroughThePropertiesPanel()
    {
        open(QStringLiteral("chapter-catmull-rom.curves"));
        window->selection().setCurrentCurve(curve(0).id);
        auto* kind = window->propertiesPanel()->findChild<QComboBox*>(QStringLiteral("kind"));
        const int hobby = kind->findData(int(engine::CurveKind::Hobby));
        QVERIFY(hobby >= 0);
        kind->setCurrentIndex(hobby);
        emit kind->activated(hobby);
        QCOMPARE(curve(0).spec.kind, engine::CurveKind::Hobby);
        QVERIFY(window->document().solved(curve(0).id));
        window->selection().selectPoints({2});
        QDoubleSpinBox* spin = window->propertiesPanel()->tensionSpin();
        QVERIFY(spin->isEnabled());
        QCOMPARE(spin->value(), 1.0);
        QCOMPARE(spin->minimum(), 0.75);
        const int before = window->document().undoStack().count();
        spin->setValue(2.5);
        QCOMPARE(curve(0).spec.tensions, (std::vector<double>{1, 1, 2.5, 1}));
        QCOMPARE(window->document().undoStack().text(before), QStringLiteral("Set tension of point 2 to 2.50"));
        window->selection().selectPoints({1});
        QCOMPARE(spin->value(), 1.0);  // the form follows the selection
        auto* startCurl = window->propertiesPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("startX"));
        auto* startLabel = window->propertiesPanel()->findChild<QLabel*>(QStringLiteral("startLabel"));
        QCOMPARE(startLabel->text(), QStringLiteral("Start curl"));
        QVERIFY(!startCurl->isHidden() && startCurl->isEnabled());
        QVERIFY(window->propertiesPanel()->findChild<QDoubleSpinBox*>(QStringLiteral("startY"))->isHidden());
        startCurl->setValue(0.0);
        QCOMPARE(curve(0).spec.start.curl, 0.0);
        QCOMPARE(window->document().undoStack().count(), before + 2);
        window->document().undoStack().undo();
        window->document().undoStack().undo();
        QCOMPARE(curve(0).spec.start.curl, 1.0);
        QVERIFY(curve(0).spec.tensions.empty());
        QCOMPARE(startCurl->value(), 1.0);
    }

    void editingAPointInTheTable()
    {
        open(QStringLiteral("chapter-function-spline.curves"));
        QTableView* table = window->pointsPanel()->table();
        const QModelIndex cell = table->model()->index(1, 1);
        table->setCurrentIndex(cell);
        table->edit(cell);
        auto* editor = table->findChild<QDoubleSpinBox*>();
        QVERIFY(editor);
        editor->selectAll();
        QTest::keyClicks(editor, QStringLiteral("3.5"));
        QTest::keyClick(editor, Qt::Key_Return);  // the delegate commits from the event loop
        QTRY_COMPARE(curve(0).spec.points[1].y(), 3.5);
        QCOMPARE(window->document().undoStack().count(), 1);
        // and the table follows the canvas selection
        window->selection().selectPoints({2});
        QCOMPARE(table->selectionModel()->selectedRows().size(), 1);
        QCOMPARE(table->selectionModel()->selectedRows().front().row(), 2);
    }

    void closingWithChangesAsksAndRespectsTheAnswer()
    {
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("pebble.curves"));
        QVERIFY(QFile::copy(examples + QStringLiteral("closed-natural.curves"), path));
        QVERIFY(window->openFile(path));
        window->editor().movePoints(curve(0).id, {0}, {Vec3(1, 1, 0)});
        answerNextMessageBox(QMessageBox::Cancel);
        QVERIFY(!window->close());
        QVERIFY(window->isVisible());
        answerNextMessageBox(QMessageBox::Save);
        QVERIFY(window->close());
        const auto saved = io::loadProject(path);
        QCOMPARE(std::get<io::LoadedProject>(saved).project.curves.front().spec.points[0], Vec3(1, 1, 0));
    }

    void discardingClosesWithoutSaving()
    {
        open(QStringLiteral("closed-natural.curves"));
        window->editor().movePoints(curve(0).id, {0}, {Vec3(5, 5, 0)});
        answerNextMessageBox(QMessageBox::Discard);
        QVERIFY(window->close());
    }

    void aBadFileShowsItsMessageAndKeepsTheDocument()
    {
        open(QStringLiteral("closed-natural.curves"));
        const model::Project before = window->document().project();
        const QString bad = curves::test::badFilePath(QStringLiteral("string-coordinate.curves"));
        QString shown;
        answerNextMessageBox(QMessageBox::Ok, &shown);
        QVERIFY(!window->openFile(bad));
        QCOMPARE(shown, bad + QStringLiteral(": curves[1].points[1][1]: expected a finite number, got \"abc\""));
        QVERIFY(window->document().project() == before);
        QVERIFY(window->windowTitle().startsWith(QStringLiteral("closed-natural.curves")));
    }

    void anUnsolvableCurveIsExplainedInTheStatusBarAndProperties()
    {
        open(QStringLiteral("chapter-function-spline.curves"));
        window->editor().movePoints(curve(0).id, {2}, {Vec3(1, 0, 0)});
        auto* status = window->findChild<QLabel*>(QStringLiteral("statusDiagnostics"));
        QCOMPARE(status->text(), QStringLiteral("Clamped spline cannot be drawn: points[2]: x must increase (x[1] = 2, x[2] = 1)"));
        QVERIFY(window->propertiesPanel()->diagnostics()->text().contains(QStringLiteral("x must increase")));
    }

    void theEquationsPanelShowsTheChaptersSystem()
    {
        open(QStringLiteral("chapter-function-spline.curves"));
        QTest::qWait(80);  // the panel refreshes from a short timer
        const QString html = window->equationsPanel()->browser()->toHtml();
        QVERIFY(html.contains(QStringLiteral("C1 at x = 2")));
        QVERIFY(html.contains(QStringLiteral("slope at x = 8")));
        QVERIFY(html.contains(QStringLiteral("-1.039474")));  // c0 = -79/76
        window->equationsPanel()->formBox()->setCurrentIndex(1);
        emit window->equationsPanel()->formBox()->activated(1);
        const QString parameterized = window->equationsPanel()->browser()->toHtml();
        QVERIFY(parameterized.contains(QStringLiteral("-4.157895")));  // c0 = -79/19
        // it follows an edit
        window->editor().setPointCoordinates(curve(0).id, 3, Vec3(8, 1, 0));
        QTest::qWait(80);
        QVERIFY(!window->equationsPanel()->browser()->toHtml().contains(QStringLiteral("-4.157895")));
    }

    void droppingAProjectFileOpensIt()
    {
        QMimeData mime;
        mime.setUrls({QUrl::fromLocalFile(examples + QStringLiteral("bspline-outline.curves"))});
        QDragEnterEvent enter(QPoint(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(window.get(), &enter);
        QVERIFY(enter.isAccepted());
        QDropEvent drop(QPointF(100, 100), Qt::CopyAction, &mime, Qt::LeftButton, Qt::NoModifier);
        QApplication::sendEvent(window.get(), &drop);
        QCOMPARE(window->document().curveCount(), 1);
        QCOMPARE(curve(0).name, QStringLiteral("Star"));
        QVERIFY(window->windowTitle().startsWith(QStringLiteral("bspline-outline.curves")));
        QMimeData text;
        text.setUrls({QUrl::fromLocalFile(QStringLiteral("/tmp/picture.png"))});
        QDragEnterEvent refused(QPoint(100, 100), Qt::CopyAction, &text, Qt::LeftButton, Qt::NoModifier);
        refused.setAccepted(false);
        QApplication::sendEvent(window.get(), &refused);
        QVERIFY(!refused.isAccepted());
    }

    void aLockedCurveCannotBeDraggedButAHiddenOneIsNotHit()
    {
        open(QStringLiteral("chapter-catmull-rom.curves"));
        window->editor().setLocked(curve(0).id, true);
        const Vec3 start = curve(0).spec.points[1];
        const QPoint from = toViewport(*window, start);
        drag(viewport(), from, from + QPoint(40, 40));
        QCOMPARE(curve(0).spec.points[1], start);
        QCOMPARE(window->document().undoStack().count(), 1);  // only the lock
        window->editor().setVisible(curve(0).id, false);
        const Vec3 on = window->document().solved(curve(0).id)->point(1, 0.5);
        QVERIFY(!window->scene()->curveAt(window->canvas()->mapToScene(toViewport(*window, on))));
    }

    void exportingFromTheDialogWritesTheChosenFormat()
    {
        open(QStringLiteral("bezier-outline.curves"));
        QTemporaryDir dir;
        const QString target = dir.filePath(QStringLiteral("leaf.dxf"));
        QSettings().remove(QStringLiteral("export/dxfCurves"));  // the default, whatever a run before chose
        bool seen = false;
        QTimer::singleShot(0, [&] {
            auto* dialog = qobject_cast<app::ExportDialog*>(QApplication::activeModalWidget());
            if (!dialog)
                return;
            const auto close = qScopeGuard([dialog] { dialog->accept(); });  // even when a check fails
            seen = true;
            dialog->setPath(target);
            QCOMPARE(dialog->options().curves, io::ExportOptions::Curves::Visible);
            QCOMPARE(dialog->options().dxfCurves, io::ExportOptions::DxfCurves::SplinePerPiece);  // exact in every CAD program
            auto* how = dialog->findChild<QComboBox*>(QStringLiteral("dxfCurves"));
            QVERIFY(how && how->isVisibleTo(dialog));
            how->setCurrentIndex(how->findData(int(io::ExportOptions::DxfCurves::SplinePerCurve)));
            QCOMPARE(dialog->options().dxfCurves, io::ExportOptions::DxfCurves::SplinePerCurve);
        });
        action("actionExport")->trigger();
        QVERIFY(seen);
        QFile f(target);
        QVERIFY(f.open(QIODevice::ReadOnly));
        QCOMPARE(f.readAll().count("SPLINE"), qsizetype(2));
        // the choices are remembered: the next dialog proposes DXF again
        QTimer::singleShot(0, [&] {
            auto* dialog = qobject_cast<app::ExportDialog*>(QApplication::activeModalWidget());
            QVERIFY(dialog && dialog->path().endsWith(QLatin1String(".dxf")));
            QCOMPARE(dialog->options().dxfCurves, io::ExportOptions::DxfCurves::SplinePerCurve);
            dialog->reject();
        });
        action("actionExport")->trigger();
    }

    void printingIsAtTrueScaleWithAFooter()
    {
        model::Project p;
        model::CurveData line;
        line.name = QStringLiteral("Ruler");
        line.spec.kind = engine::CurveKind::Natural;
        line.spec.points = {Vec3(0, 0, 0), Vec3(100, 0, 0)};
        line.style = {Qt::black, 0.8};
        p.curves.push_back(line);
        const test::PrintedPage page = test::printed(p, QStringLiteral("ruler.curves"), {false, false});
        QVERIFY2(!page.image.isNull(), "pdftoppm (poppler-utils) rendered nothing");
        const QRect ink = page.inkAboveFooter();  // one pixel per millimetre: the line is 100 px long
        QVERIFY2(std::abs(ink.width() - 1 - 100) <= 2, qPrintable(QStringLiteral("%1 mm").arg(ink.width() - 1)));
        QVERIFY(page.text.contains(QStringLiteral("ruler.curves — scale 1:1 (mm)")));
    }

    void printingPutsATrueSizeRulerInTheFooter()
    {
        for (const model::Units units : {model::Units::Millimetres, model::Units::Inches}) {
            QTemporaryDir dir;
            model::Project p;
            p.units = units;
            model::CurveData c;
            c.spec.kind = engine::CurveKind::Natural;
            c.spec.points = {Vec3(0, 0, 0), Vec3(20, 10, 0)};
            p.curves.push_back(c);
            QPrinter printer(QPrinter::HighResolution);
            printer.setOutputFormat(QPrinter::PdfFormat);
            printer.setOutputFileName(dir.filePath(QStringLiteral("ruler.pdf")));
            printer.setPageSize(QPageSize(QPageSize::A4));
            app::printDrawing(printer, p, QStringLiteral("r.curves"), {true, true});  // fitted: the ruler stays true size
            QProcess render;
            render.start(QStringLiteral("pdftoppm"), {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("254"), QStringLiteral("-singlefile"),
                                                      dir.filePath(QStringLiteral("ruler.pdf")), dir.filePath(QStringLiteral("ruler"))});
            QVERIFY(render.waitForFinished(30000));
            const QImage page(dir.filePath(QStringLiteral("ruler.png")));  // ten pixels per millimetre
            QVERIFY(!page.isNull());
            // the baseline: the longest dark run of a row in the bottom 30 mm
            int bestLength = 0, baseline = -1, start = 0;
            for (int y = page.height() - 300; y < page.height(); ++y)
                for (int x = 0, run = 0; x < page.width(); ++x) {
                    run = qGray(page.pixel(x, y)) < 128 ? run + 1 : 0;
                    if (run > bestLength) {
                        bestLength = run;
                        baseline = y;
                        start = x - run + 1;
                    }
                }
            const bool inches = units == model::Units::Inches;
            const double expected = inches ? 1016.0 : 1000.0;  // 4 in or 100 mm
            QVERIFY2(std::abs(bestLength - expected) <= 4, qPrintable(QStringLiteral("%1 px").arg(bestLength)));
            // ticks: dark runs just above the baseline, every mm (every 1/16 in)
            int ticks = 0;
            const int y = baseline - 6;
            for (int x = start - 3, dark = 0; x <= start + bestLength + 3; ++x) {
                const bool d = qGray(page.pixel(x, y)) < 160;
                ticks += d && !dark ? 1 : 0;
                dark = d;
            }
            QCOMPARE(ticks, inches ? 65 : 101);
            QProcess text;
            text.start(QStringLiteral("pdftotext"), {dir.filePath(QStringLiteral("ruler.pdf")), QStringLiteral("-")});
            QVERIFY(text.waitForFinished(30000));
            QVERIFY(QString::fromUtf8(text.readAllStandardOutput()).contains(inches ? QStringLiteral("4 in: measure it") : QStringLiteral("100 mm: measure it")));
        }
    }

    void thePrintPreviewOpensFromTheWindow()
    {
        open(QStringLiteral("closed-natural.curves"));
        bool seen = false;
        QStringList toggles;
        QTimer::singleShot(200, [&] {
            auto* preview = qobject_cast<QPrintPreviewDialog*>(QApplication::activeModalWidget());
            seen = preview != nullptr;
            if (!preview)
                return;
            for (QAction* a : preview->findChild<QToolBar*>()->actions())
                if (a->isCheckable() && (a->text() == QStringLiteral("Fit to Page") || a->text() == QStringLiteral("Ruler"))) {
                    toggles << a->text() + (a->isChecked() ? QStringLiteral(" on") : QStringLiteral(" off"));
                    if (a->text() == QStringLiteral("Ruler"))
                        a->setChecked(false);  // remembered for the next print
                }
            preview->reject();
        });
        action("actionPrintPreview")->trigger();
        QVERIFY(seen);
        QCOMPARE(toggles, (QStringList{QStringLiteral("Fit to Page off"), QStringLiteral("Ruler on")}));
        QCOMPARE(QSettings().value(QStringLiteral("print/ruler")).toBool(), false);
        // the print dialog offers the same on a tab of its own
        bool offered = false;
        QTimer::singleShot(200, [&] {
            QWidget* dialog = QApplication::activeModalWidget();
            if (!dialog)
                return;
            auto* ruler = dialog->findChild<QCheckBox*>(QStringLiteral("printRuler"));
            offered = ruler && !ruler->isChecked() && dialog->findChild<QCheckBox*>(QStringLiteral("printFitToPage"));
            dialog->close();
        });
        action("actionPrint")->trigger();
        QVERIFY(offered);
        QSettings().remove(QStringLiteral("print/ruler"));
    }

    void copyPasteAndCutCurves()
    {
        open(QStringLiteral("bezier-outline.curves"));
        window->selection().setCurrentCurve(curve(1).id);
        action("actionCopy")->trigger();
        action("actionPaste")->trigger();
        QCOMPARE(window->document().curveCount(), 3);
        // a grid step right and down, named after the original
        const double step = window->scene()->gridStep();
        QCOMPARE(curve(2).spec, engine::translatedSpec(curve(1).spec, Vec3(step, -step, 0)));
        QCOMPARE(curve(2).name, curve(1).name + QStringLiteral(" copy"));
        QCOMPARE(window->document().undoStack().text(0), QStringLiteral("Paste %1").arg(curve(1).name));
        QCOMPARE(window->selection().currentCurve(), curve(2).id);
        action("actionPaste")->trigger();  // again: two steps away, another name
        QCOMPARE(curve(3).spec, engine::translatedSpec(curve(1).spec, Vec3(2 * step, -2 * step, 0)));
        QCOMPARE(curve(3).name, curve(1).name + QStringLiteral(" copy 2"));
        window->document().undoStack().undo();
        action("actionCut")->trigger();
        QCOMPARE(window->document().curveCount(), 2);
        action("actionPaste")->trigger();
        QCOMPARE(window->document().curveCount(), 3);
        QCOMPARE(window->document().undoStack().count(), 3);  // paste, cut, paste: each undoable
    }

    void recentFilesAreRemembered()
    {
        open(QStringLiteral("chapter-hermite.curves"));
        auto* recent = window->findChild<QMenu*>(QStringLiteral("menuOpenRecent"));
        QVERIFY(recent && recent->isEnabled());
        QVERIFY(recent->actions().front()->text().endsWith(QStringLiteral("chapter-hermite.curves")));
        open(QStringLiteral("chapter-cubic.curves"));
        recent->actions().at(1)->trigger();  // the older one, now second
        QCOMPARE(curve(0).name, QStringLiteral("Hermite segment"));
    }

    void newDrawingsUseThePreferredUnits()
    {
        bool shown = false;
        QTimer::singleShot(0, [&shown] {  // chosen in Edit > Preferences
            auto* dialog = qobject_cast<QDialog*>(QApplication::activeModalWidget());
            auto* units = dialog ? dialog->findChild<QComboBox*>(QStringLiteral("units")) : nullptr;
            if (!units)
                return;
            shown = true;
            units->setCurrentIndex(units->findData(QStringLiteral("in")));
            dialog->accept();
        });
        action("actionPreferences")->trigger();
        QVERIFY(shown);
        QCOMPARE(QSettings().value(QStringLiteral("new/units")).toString(), QStringLiteral("in"));
        action("actionNew")->trigger();
        QCOMPARE(window->document().project().units, model::Units::Inches);
        QSettings().remove(QStringLiteral("new/units"));
    }

    void zoomKeepsThePointUnderTheCursorAndFitShowsAll()
    {
        open(QStringLiteral("bspline-outline.curves"));
        view::CurveView* canvas = window->canvas();
        // the view scrolls by whole pixels, so each zoom keeps the point within a pixel or two
        const QPoint cursor(200, 150);
        QPointF scenePoint = canvas->mapToScene(cursor);
        canvas->zoomAt(cursor, 1.7);
        QVERIFY((canvas->mapFromScene(scenePoint) - cursor).manhattanLength() <= 2);
        scenePoint = canvas->mapToScene(cursor);
        QWheelEvent wheel(QPointF(cursor), QPointF(canvas->viewport()->mapToGlobal(cursor)), {}, QPoint(0, 240),
                          Qt::NoButton, Qt::NoModifier, Qt::NoScrollPhase, false);
        QApplication::sendEvent(canvas->viewport(), &wheel);
        QVERIFY((canvas->mapFromScene(scenePoint) - cursor).manhattanLength() <= 2);
        action("actionZoomToFit")->trigger();
        const QRectF visible = canvas->mapToScene(canvas->viewport()->rect()).boundingRect();
        QVERIFY(visible.contains(window->scene()->contentRect()));
        action("actionActualSize")->trigger();
        QVERIFY(std::abs(canvas->zoom() - canvas->logicalDpiX() / 25.4) < 1e-9);
    }
};

QTEST_MAIN(MainWindowTest)
#include "tst_main_window.moc"
