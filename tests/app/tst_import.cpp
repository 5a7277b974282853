// File ▸ Import ▸ Points… (Ctrl+Shift+O) through the window: the file dialog, then the import
// dialog with the layout detected (semicolons, decimal commas, a header), its summary and the
// line that gives no point listed; the kind chosen there; the curves arrive in one undo step.

#include "support/gui_support.h"

#include "view/curve_scene.h"

#include <QComboBox>
#include <QDialogButtonBox>
#include <QFileDialog>
#include <QLabel>
#include <QPlainTextEdit>
#include <QPushButton>
#include <QStandardPaths>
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
        QCOMPARE(first.spec.kind, CurveKind::Natural);
        QCOMPARE(first.spec.points, (std::vector{Vec3(0, 0, 0), Vec3(10.5, 4, 0), Vec3(20, -1, 0)}));
        QCOMPARE(w->document().curveAt(1).spec.points.size(), std::size_t(3));
        QVERIFY(w->document().solved(first.id));
        QCOMPARE(w->selection().currentCurve(), first.id);
        w->document().undoStack().undo();
        QCOMPARE(w->document().curveCount(), 0);
        test::closeWindow(w);
    }
};

QTEST_MAIN(ImportTest)
#include "tst_import.moc"
