// Invariants of the code's shape, beside the Qt-free engine test: dependencies point one way
// (app -> view -> model -> engine, io -> model/engine), so no module includes a header of one
// above it or beside it; and the Document's raw mutators are called only from the commands
// (src/model/commands), so every change passes through the undo stack.

#include <QDirIterator>
#include <QFile>
#include <QRegularExpression>
#include <QTest>

namespace {

struct Source {
    QString path;
    QString text;
};

std::vector<Source> sourcesUnder(const QString& module)
{
    std::vector<Source> files;
    QDirIterator it(QStringLiteral(CURVES_SOURCE_DIR "/src/") + module, {QStringLiteral("*.h"), QStringLiteral("*.cpp")},
                    QDir::Files, QDirIterator::Subdirectories);
    while (it.hasNext()) {
        QFile file(it.next());
        if (file.open(QIODevice::ReadOnly))
            files.push_back({file.fileName(), QString::fromUtf8(file.readAll())});
    }
    return files;
}

}  // namespace

class Layering final : public QObject {
    Q_OBJECT
private slots:
    void includesPointOneWay_data()
    {
        QTest::addColumn<QString>("module");
        QTest::addColumn<QStringList>("forbidden");
        QTest::newRow("engine") << QStringLiteral("engine") << QStringList{"model", "view", "io", "app"};
        QTest::newRow("model") << QStringLiteral("model") << QStringList{"view", "io", "app"};
        QTest::newRow("view") << QStringLiteral("view") << QStringList{"io", "app"};
        QTest::newRow("io") << QStringLiteral("io") << QStringList{"view", "app"};
    }

    void includesPointOneWay()
    {
        QFETCH(QString, module);
        QFETCH(QStringList, forbidden);
        const QRegularExpression include(QStringLiteral("^\\s*#\\s*include\\s*\"(%1)/[^\"]+\"").arg(forbidden.join(QLatin1Char('|'))),
                                         QRegularExpression::MultilineOption);
        const auto files = sourcesUnder(module);
        QVERIFY2(files.size() >= 5, qPrintable(module + QStringLiteral(": sources not found")));
        for (const Source& f : files) {
            const auto match = include.match(f.text);
            QVERIFY2(!match.hasMatch(), qPrintable(f.path + QStringLiteral(": ") + match.captured(0).trimmed()));
        }
    }

    void onlyCommandsCallTheDocumentsMutators()
    {
        // a call on anything named like a document: document.setSpec(...), m_document->setPoints(...)
        const QRegularExpression call(QStringLiteral(
            "\\b(m_document|document|doc|m_doc|document\\(\\))\\s*(\\.|->)\\s*(insertCurve|takeCurve|moveCurve|setPoints|setTangents|"
            "insertPoints|removePoints|setSpec|setName|setStyle|setVisible|setLocked|setUnits|setTitle|setProperties)\\s*\\("));
        int checked = 0;
        for (const QString& module : {QStringLiteral("model"), QStringLiteral("view"), QStringLiteral("io"), QStringLiteral("app")})
            for (const Source& f : sourcesUnder(module)) {
                if (f.path.contains(QStringLiteral("/src/model/commands/")) || f.path.endsWith(QStringLiteral("/src/model/document.cpp")))
                    continue;
                const auto match = call.match(f.text);
                QVERIFY2(!match.hasMatch(), qPrintable(f.path + QStringLiteral(": ") + match.captured(0)));
                ++checked;
            }
        QVERIFY(checked >= 30);
        // and the regular expression does find such a call where one is
        QVERIFY(call.match(QStringLiteral("    m_document.setSpec(m_curve, m_to);")).hasMatch());
    }
};

QTEST_APPLESS_MAIN(Layering)
#include "tst_layering.moc"
