#pragma once
// The corpus of bad project files (tests/data/bad) and the message each must give.

#include <QFile>
#include <QList>
#include <QPair>
#include <QString>

namespace curves::test {

// (file name, message after "FILE: ") from tests/data/<corpus>/expected.tsv: bad project files
// by default, bad-points, bad-svg, bad-dxf for the importers
inline QList<QPair<QString, QString>> badFiles(const QString& corpus = QStringLiteral("bad"))
{
    QList<QPair<QString, QString>> cases;
    QFile f(QStringLiteral(CURVES_TEST_DATA "/") + corpus + QStringLiteral("/expected.tsv"));
    if (!f.open(QIODevice::ReadOnly | QIODevice::Text))
        return cases;
    for (const QByteArray& line : f.readAll().split('\n')) {
        if (line.isEmpty() || line.startsWith('#'))
            continue;
        const int tab = line.indexOf('\t');
        cases.append({QString::fromUtf8(line.left(tab)), QString::fromUtf8(line.mid(tab + 1))});
    }
    return cases;
}

inline QString badFilePath(const QString& name)
{
    return QStringLiteral(CURVES_TEST_DATA "/bad/") + name;
}

}  // namespace curves::test
