// Invariant: nothing under src/engine includes a Qt header, so the engine builds and is reusable
// without Qt (its CMake target also refuses to link anything but Eigen).

#include <QDirIterator>
#include <QFile>
#include <QRegularExpression>
#include <QTest>

class EngineIsQtFree final : public QObject {
    Q_OBJECT
private slots:
    void noEngineFileIncludesAQtHeader()
    {
        const QRegularExpression qtInclude(QStringLiteral("^\\s*#\\s*include\\s*[<\"](Q|qt)[A-Za-z]*"),
                                           QRegularExpression::MultilineOption);
        QDirIterator it(QStringLiteral(CURVES_SOURCE_DIR "/src/engine"), {"*.h", "*.cpp"}, QDir::Files,
                        QDirIterator::Subdirectories);
        int files = 0;
        while (it.hasNext()) {
            QFile file(it.next());
            QVERIFY(file.open(QIODevice::ReadOnly));
            const QString source = QString::fromUtf8(file.readAll());
            const auto match = qtInclude.match(source);
            QVERIFY2(!match.hasMatch(), qPrintable(file.fileName() + ": includes " + match.captured(0).trimmed()));
            ++files;
        }
        QVERIFY2(files >= 10, "the engine sources were not found");
    }
};

QTEST_APPLESS_MAIN(EngineIsQtFree)
#include "tst_engine_is_qt_free.moc"
