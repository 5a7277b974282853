#pragma once
// Reads a committed reference file (tests/data/golden) a line at a time: visit(word, rest, line)
// gets each line's first word, a stream over what follows it, and the whole line. False when the
// file cannot be read.

#include <QFile>
#include <QString>

#include <sstream>
#include <string>

namespace curves::test {

template <typename Visit>
bool forEachReferenceLine(const QString& path, Visit&& visit)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly | QIODevice::Text))
        return false;
    std::istringstream all(file.readAll().toStdString());
    std::string line;
    while (std::getline(all, line)) {
        std::istringstream rest(line);
        std::string word;
        rest >> word;
        visit(word, rest, line);
    }
    return true;
}

}  // namespace curves::test
