// File ▸ Import through the window. Points… (Ctrl+Shift+O): the file dialog, then the import
// dialog with the layout detected (semicolons, decimal commas, a header), its summary and the
// line that gives no point listed; the kind chosen there; the curves arrive in one undo step.
// SVG… (Ctrl+I): the curves at true size in the drawing's units, the report of what was left out
// shown first (Cancel imports nothing), none when only arcs were approximated. DXF…: the same
// way, from the File ▸ Import menu. Curve ▸ Fit… (Ctrl+Shift+F): a dense curve replaced by few
// control points within the tolerance, the count and deviation shown first, one undo step.

#include "support/gui_support.h"

#include "engine/analysis.h"
#include "view/curve_scene.h"

#include <cmath>

#include <QCheckBox>
#include <QDoubleSpinBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QLabel>
#include <QListWidget>
#include <QMenu>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardPaths>
#include <QStatusBar>
#include <QTemporaryDir>
#include <QTest>

using namespace curves;
using engine::CurveKind;
using engine::Vec3;

class ImportTest : public QObject {
    Q_OBJECT
private slots:
    void initTestCase() { QStandardPaths::setTestModeEnabled(true); }

    void pointsFromATextFile()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("profile.csv"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            f.write("x;y\n0;0\n10,5;4\n20;-1\n\n0;10\n5;12\n9;10\nbad;1\n");
        }
        test::whenModal([](QWidget* d) { return qobject_cast<QFileDialog*>(d) != nullptr; },
                        [path](QWidget* d) {
                            auto* files = static_cast<QFileDialog*>(d);
                            files->selectFile(path);
                            QMetaObject::invokeMethod(files, "accept");  // as its Open button does
                        });
        QString summary, skipped;
        test::whenModal([](QWidget* d) { return d->objectName() == QStringLiteral("importPointsDialog"); },
                        [&](QWidget* d) {
                            summary = d->findChild<QLabel*>(QStringLiteral("summary"))->text();
                            skipped = d->findChild<QPlainTextEdit*>(QStringLiteral("skippedLines"))->toPlainText();
                            auto* kind = d->findChild<QComboBox*>(QStringLiteral("kind"));
                            kind->setCurrentIndex(kind->findData(int(CurveKind::Natural)));
                            d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
                        });
        const int steps = w->document().undoStack().count();
        QTest::keySequence(w.get(), test::action(*w, "actionImportPoints")->shortcut());
        QCOMPARE(summary, QStringLiteral("6 points in 2 curves; 1 lines give no point"));
        QCOMPARE(skipped, QStringLiteral("line 9: column 1 (\"x\") is not a number: \"bad\""));
        QCOMPARE(w->document().curveCount(), 2);
        QCOMPARE(w->document().undoStack().count(), steps + 1);
        const model::CurveData& first = w->document().curveAt(0);
        QVERIFY(first.spec.kind != CurveKind::Bezier);
        QCOMPARE(first.spec.kind, CurveKind::Natural);
        QCOMPARE(first.spec.points, (std::vector{Vec3(0, 0, 0), Vec3(10.5, 4, 0), Vec3(20, -1, 0)}));
        QCOMPARE(w->document().curveAt(1).spec.points.size(), std::size_t(3));
        QVERIFY(w->document().solved(first.id));
        QCOMPARE(w->selection().currentCurve(), first.id);
        w->document().undoStack().undo();
        QCOMPARE(w->document().curveCount(), 0);
        test::closeWindow(w);
    }

    void pointsFittedAtImport()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        QTemporaryDir dir;
        const QString path = dir.filePath(QStringLiteral("scan.csv"));
        {
            QFile f(path);
            QVERIFY(f.open(QIODevice::WriteOnly));
            for (int i = 0; i < 3000; ++i)
                f.write(QByteArray::number(20 * std::cos(i * 2 * M_PI / 3000), 'g', 17) + ',' +
                        QByteArray::number(20 * std::sin(i * 2 * M_PI / 3000), 'g', 17) + '\n');
        }
        test::whenModal([](QWidget* d) { return qobject_cast<QFileDialog*>(d) != nullptr; },
                        [path](QWidget* d) {
                            auto* files = static_cast<QFileDialog*>(d);
                            files->selectFile(path);
                            QMetaObject::invokeMethod(files, "accept");
                        });
        test::whenModal([](QWidget* d) { return d->objectName() == QStringLiteral("importPointsDialog"); },
                        [&](QWidget* d) {
                            d->findChild<QCheckBox*>(QStringLiteral("closed"))->setChecked(true);
                            d->findChild<QCheckBox*>(QStringLiteral("fitOnImport"))->setChecked(true);
                            d->findChild<QDoubleSpinBox*>(QStringLiteral("fitTolerance"))->setValue(0.005);
                            d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
                        });
        test::action(*w, "actionImportPoints")->trigger();
        QCOMPARE(w->document().curveCount(), 1);
        const model::CurveData& circle = w->document().curveAt(0);
        QCOMPARE(circle.spec.kind, CurveKind::Bezier);
        QVERIFY(circle.spec.closed);
        QVERIFY2(circle.spec.points.size() < 60, qPrintable(QString::number(circle.spec.points.size())));
        const auto* solved = w->document().solved(circle.id);
        QVERIFY(solved);
        for (int i = 0; i < 24; ++i)
            QVERIFY(std::abs(solved->point(i % solved->segmentCount(), 0.37).norm() - 20) < 0.006);
        test::closeWindow(w);
    }

    void svgFromAFile()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        QCOMPARE(w->document().project().units, model::Units::Millimetres);
        QTemporaryDir dir;
        const auto write = [&](const char* name, const QByteArray& svg) {
            QFile f(dir.filePath(QLatin1String(name)));
            if (f.open(QIODevice::WriteOnly))
                f.write(svg);
            return f.fileName();
        };
        const QString withText = write("sign.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"2in\" height=\"1in\" viewBox=\"0 0 2 1\">\n"
                                                   "<path id=\"edge\" d=\"M 0 0 L 2 0\" stroke=\"#ff0000\" stroke-width=\"0.01\"/>\n"
                                                   "<text>SALE</text>\n</svg>\n");
        const auto chooseFile = [](const QString& path) {
            test::whenModal([](QWidget* d) { return qobject_cast<QFileDialog*>(d) != nullptr; },
                            [path](QWidget* d) {
                                auto* files = static_cast<QFileDialog*>(d);
                                files->selectFile(path);
                                QMetaObject::invokeMethod(files, "accept");
                            });
        };
        // the report first: Cancel leaves the drawing as it was
        chooseFile(withText);
        QStringList notes;
        test::whenModal([](QWidget* d) { return d->objectName() == QStringLiteral("importReport"); },
                        [&](QWidget* d) {
                            auto* list = d->findChild<QListWidget*>(QStringLiteral("reportNotes"));
                            for (int i = 0; i < list->count(); ++i)
                                notes << list->item(i)->text();
                            d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Cancel)->click();
                        });
        const int steps = w->document().undoStack().count();
        QTest::keySequence(w.get(), test::action(*w, "actionImportSvg")->shortcut());
        QCOMPARE(notes, QStringList{QStringLiteral("Left out — line 3, <text>: text is not imported (in Inkscape, Path ▸ Object to Path makes it paths)")});
        QCOMPARE(w->document().curveCount(), 0);
        QCOMPARE(w->document().undoStack().count(), steps);
        // Import: one undo step, in millimetres
        chooseFile(withText);
        test::whenModal([](QWidget* d) { return d->objectName() == QStringLiteral("importReport"); },
                        [](QWidget* d) { d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click(); });
        test::action(*w, "actionImportSvg")->trigger();  // the menu item
        QCOMPARE(w->document().curveCount(), 1);
        QCOMPARE(w->document().undoStack().count(), steps + 1);
        const model::CurveData& edge = w->document().curveAt(0);
        QCOMPARE(edge.name, QStringLiteral("edge"));
        QCOMPARE(edge.spec.kind, CurveKind::Bezier);
        QCOMPARE(edge.spec.points.back(), Vec3(50.8, 0, 0));  // 2 in
        QCOMPARE(edge.style.color, QColor(255, 0, 0));
        QVERIFY(std::abs(edge.style.width - 0.254) < 1e-15);
        QVERIFY(w->document().solved(edge.id));
        QCOMPARE(w->selection().currentCurve(), edge.id);
        // only arcs approximated: no report, the approximation said in the status bar
        chooseFile(write("ring.svg", "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"10mm\" height=\"10mm\" viewBox=\"0 0 10 10\">"
                                     "<circle cx=\"5\" cy=\"5\" r=\"4\" stroke=\"blue\"/></svg>"));
        test::action(*w, "actionImportSvg")->trigger();  // the menu item
        QCOMPARE(w->document().curveCount(), 2);
        QVERIFY(w->document().curveAt(1).spec.closed);
        QVERIFY(w->statusBar()->currentMessage().contains(QStringLiteral("elliptical arcs drawn as cubic pieces")));
        w->document().undoStack().undo();
        w->document().undoStack().undo();
        QCOMPARE(w->document().curveCount(), 0);
        test::closeWindow(w);
    }

    void dxfFromAFile()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        test::whenModal([](QWidget* d) { return qobject_cast<QFileDialog*>(d) != nullptr; },
                        [](QWidget* d) {
                            auto* files = static_cast<QFileDialog*>(d);
                            files->selectFile(QStringLiteral(CURVES_TEST_DATA "/dxf/shapes-r2018.dxf"));
                            QMetaObject::invokeMethod(files, "accept");
                        });
        QString summary;
        test::whenModal([](QWidget* d) { return d->objectName() == QStringLiteral("importReport"); },
                        [&](QWidget* d) {
                            summary = d->findChild<QLabel*>(QStringLiteral("reportSummary"))->text();
                            d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
                        });
        // through the menu, as a user finds it
        QMenu* import = w->findChild<QMenu*>(QStringLiteral("menuImport"));
        QVERIFY(import && import->actions().contains(test::action(*w, "actionImportDxf")));
        test::action(*w, "actionImportDxf")->trigger();
        QVERIFY2(summary.startsWith(QStringLiteral("shapes-r2018.dxf gives 16 curves")), qPrintable(summary));
        QCOMPARE(w->document().curveCount(), 16);
        const model::CurveData& line = w->document().curveAt(0);
        QCOMPARE(line.name, QStringLiteral("Outline"));
        QCOMPARE(line.spec.points.back(), Vec3(100, 0, 0));
        QCOMPARE(line.style.color, QColor(255, 0, 0));
        w->document().undoStack().undo();
        QCOMPARE(w->document().curveCount(), 0);
        test::closeWindow(w);
    }

    void fitFromTheCurveMenu()
    {
        auto w = test::shownWindow();
        QVERIFY(w);
        std::vector<Vec3> circle;
        for (int i = 0; i < 2000; ++i)
            circle.emplace_back(30 * std::cos(i * 2 * M_PI / 2000), 30 * std::sin(i * 2 * M_PI / 2000), 0);
        model::CurveData dense;
        dense.name = QStringLiteral("Scan");
        dense.spec.kind = CurveKind::CatmullRom;
        dense.spec.closed = true;
        dense.spec.points = circle;
        const model::CurveId id = w->editor().addCurve(dense);
        w->selection().setCurrentCurve(id);
        const int steps = w->document().undoStack().count();
        QString bezierSummary, bsplineSummary;
        test::whenModal([](QWidget* d) { return d->objectName() == QStringLiteral("fitDialog"); },
                        [&](QWidget* d) {
                            bezierSummary = d->findChild<QLabel*>(QStringLiteral("fitSummary"))->text();
                            auto* method = d->findChild<QComboBox*>(QStringLiteral("fitMethod"));
                            method->setCurrentIndex(method->findData(int(CurveKind::BSpline)));
                            bsplineSummary = d->findChild<QLabel*>(QStringLiteral("fitSummary"))->text();
                            d->findChild<QDialogButtonBox*>()->button(QDialogButtonBox::Ok)->click();
                        });
        QTest::keySequence(w.get(), test::action(*w, "actionFit")->shortcut());
        QVERIFY2(bezierSummary.contains(QStringLiteral("instead of 2000")), qPrintable(bezierSummary));
        QVERIFY2(bsplineSummary.contains(QStringLiteral("instead of 2000")), qPrintable(bsplineSummary));
        const model::CurveData& fitted = *w->document().curve(id);
        QCOMPARE(fitted.spec.kind, CurveKind::BSpline);
        QVERIFY(fitted.spec.closed);
        QVERIFY(fitted.spec.points.size() < 40);
        QCOMPARE(fitted.name, QStringLiteral("Scan"));
        QCOMPARE(w->document().undoStack().count(), steps + 1);
        const double tolerance = 5e-4 * 60 * std::sqrt(2.0);  // the default: 0.05 % of the points' extent
        const auto* solved = w->document().solved(id);
        QVERIFY(solved);
        for (std::size_t i = 0; i < circle.size(); i += 50)
            QVERIFY(engine::nearestPoint(*solved, circle[i])->distance <= tolerance);
        w->document().undoStack().undo();
        QCOMPARE(w->document().curve(id)->spec.points.size(), std::size_t(2000));
        test::closeWindow(w);
    }
};

QTEST_MAIN(ImportTest)
#include "tst_import.moc"
