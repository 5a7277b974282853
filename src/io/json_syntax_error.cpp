#include "io/json_syntax_error.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QSet>
#include <QStringList>

#include <vector>

namespace curves::io {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("ProjectReader", text);
}

// One open object or array on the way to the error.
struct Frame {
    bool object = false;
    QString key;             // object: the name of the member being read
    int items = 0;           // array: the index of the item being read
    bool afterValue = false;  // a value was just read: a separator or the closing bracket comes next
    QSet<QString> names;     // object, when looking for duplicates: the names read so far
};

bool isDelimiter(char c)
{
    return c == ',' || c == ':' || c == ']' || c == '}' || c == ' ' || c == '\t' || c == '\r' || c == '\n';
}

// The text of a JSON string whose quotes are at `open` and `close`, escapes decoded.
QString stringAt(const QByteArray& json, qsizetype open, qsizetype close)
{
    const QByteArray raw = json.mid(open, close - open + 1);
    if (!raw.contains('\\'))
        return QString::fromUtf8(raw.mid(1, raw.size() - 2));
    const QJsonDocument decoded = QJsonDocument::fromJson("[" + raw + "]");
    return decoded.array().at(0).toString();
}

// "curves[0].points[1]": the path to the value being read in the innermost container (or, with
// `container`, to that container itself).
QString pathOf(const std::vector<Frame>& stack, bool container = false)
{
    QString path;
    for (std::size_t k = 0; k < stack.size(); ++k) {
        const Frame& f = stack[k];
        if (container && k + 1 == stack.size())
            break;
        if (f.object) {
            if (!f.key.isEmpty())
                path += (path.isEmpty() ? QString() : QStringLiteral(".")) + f.key;
        } else {
            path += QStringLiteral("[%1]").arg(f.items);
        }
    }
    return path;
}

// The containers open at `end` and where the last value before it ended, by scanning the text
// with the grammar's structure only (strings, brackets, separators); the text before a syntax
// error is well formed, so this is exact there.
struct Scan {
    std::vector<Frame> stack;
    qsizetype lastValueEnd = -1;
    QString lastKey;  // the last member name read (for "expected ':' after the name ...")
    qsizetype duplicateAt = -1;  // with findDuplicates: where a name was read a second time
    QString duplicatePath;
};

Scan scan(const QByteArray& json, qsizetype end, bool findDuplicates = false)
{
    Scan s;
    auto valueRead = [&s](qsizetype at) {
        s.lastValueEnd = at;
        if (!s.stack.empty())
            s.stack.back().afterValue = true;
    };
    for (qsizetype i = 0; i < end && i < json.size(); ++i) {
        const char c = json[i];
        const bool startsValue = !isDelimiter(c);
        if (startsValue && !s.stack.empty() && s.stack.back().afterValue)
            break;  // a value where a separator belongs: the error is here
        if (c == '"') {
            qsizetype j = i + 1;
            while (j < json.size() && json[j] != '"')
                j += json[j] == '\\' ? 2 : 1;
            const bool isKey = !s.stack.empty() && s.stack.back().object && !s.stack.back().afterValue &&
                               s.stack.back().key.isNull();
            if (isKey) {
                Frame& f = s.stack.back();
                const QString name = stringAt(json, i, j);
                f.key = name.isNull() ? QStringLiteral("") : name;  // never null once read
                s.lastKey = f.key;
                if (findDuplicates) {
                    if (f.names.contains(f.key)) {
                        s.duplicateAt = i;
                        s.duplicatePath = pathOf(s.stack);
                        return s;
                    }
                    f.names.insert(f.key);
                }
            } else {
                valueRead(j + 1);
            }
            i = j;
        } else if (c == '{' || c == '[') {
            Frame opened;
            opened.object = c == '{';
            s.stack.push_back(std::move(opened));
        } else if (c == '}' || c == ']') {
            if (!s.stack.empty())
                s.stack.pop_back();
            valueRead(i + 1);
        } else if (c == ',') {
            if (!s.stack.empty()) {
                Frame& f = s.stack.back();
                f.afterValue = false;
                if (f.object)
                    f.key = QString();  // a name comes next
                else
                    ++f.items;
            }
        } else if (c == ':' || c == ' ' || c == '\t' || c == '\n' || c == '\r') {
            continue;
        } else {  // a number or a literal
            qsizetype j = i;
            while (j < json.size() && !isDelimiter(json[j]))
                ++j;
            valueRead(j);
            i = j - 1;
        }
    }
    return s;
}

QString lineAndColumn(const QByteArray& json, qsizetype offset)
{
    const QByteArray before = json.left(offset);
    const qsizetype line = before.count('\n') + 1;
    const qsizetype column = offset - (before.lastIndexOf('\n') + 1) + 1;
    return tr("line %1, column %2").arg(line).arg(column);
}

}  // namespace

std::optional<Error> jsonDuplicateName(const QByteArray& json, const QString& source)
{
    const Scan s = scan(json, json.size(), true);
    if (s.duplicateAt < 0)
        return std::nullopt;
    return Error{source, s.duplicatePath,
                 tr("given twice in one object (the second time at %1); each name may appear only once")
                     .arg(lineAndColumn(json, s.duplicateAt))};
}

std::optional<Error> jsonLimitError(const QByteArray& json, const QString& source, int maxDepth, qsizetype maxStringBytes)
{
    const char* text = json.constData();
    const qsizetype size = json.size();
    auto at = [&](qsizetype offset) {
        const QString path = pathOf(scan(json, offset).stack);
        return lineAndColumn(json, offset) + (path.isEmpty() ? QString() : QStringLiteral(" (%1)").arg(path));
    };
    int depth = 0;
    for (qsizetype i = 0; i < size; ++i) {
        const char c = text[i];
        if (c == '"') {
            const qsizetype open = i;
            for (++i; i < size && text[i] != '"'; ++i) {
                if (text[i] == '\\')
                    ++i;
                if (i - open > maxStringBytes)
                    return Error{source, at(open), tr("a string of more than %L1 bytes, the most a project file allows in one string")
                                                       .arg(maxStringBytes)};
            }
        } else if (c == '[' || c == '{') {
            if (++depth > maxDepth)
                return Error{source, lineAndColumn(json, i), tr("nested deeper than %1 levels; a project file needs at most 5").arg(maxDepth)};
        } else if (c == ']' || c == '}') {
            --depth;
        }
    }
    return std::nullopt;
}

Error jsonSyntaxError(const QByteArray& json, const QJsonParseError& error, const QString& source)
{
    const Scan s = scan(json, error.offset);
    const bool atEnd = json.mid(error.offset).trimmed().isEmpty();
    const QString path = pathOf(s.stack);
    if (atEnd && !s.stack.empty() && (error.error == QJsonParseError::UnterminatedObject ||
                                      error.error == QJsonParseError::UnterminatedArray ||
                                      error.error == QJsonParseError::MissingObject || error.error == QJsonParseError::IllegalValue)) {
        const QString closing = s.stack.back().object ? QStringLiteral("}") : QStringLiteral("]");
        const QString container = pathOf(s.stack, true);
        const QString where = container.isEmpty() ? tr("the document") : container;
        return {source, lineAndColumn(json, error.offset), tr("the file ends inside %1: expected '%2'").arg(where, closing)};
    }
    const bool separatorMissing = error.error == QJsonParseError::UnterminatedObject ||
                                  error.error == QJsonParseError::UnterminatedArray ||
                                  error.error == QJsonParseError::MissingValueSeparator;
    if (separatorMissing && !s.stack.empty() && s.stack.back().afterValue && s.lastValueEnd >= 0) {
        const Frame& f = s.stack.back();
        const QString message = f.object
            ? tr("expected ',' or '}' after the value of \"%1\"").arg(f.key) + (s.stack.size() > 1 ? QStringLiteral(" (%1)").arg(path) : QString())
            : tr("expected ',' or ']' after %1").arg(path);
        return {source, lineAndColumn(json, s.lastValueEnd), message};
    }
    if (error.error == QJsonParseError::MissingNameSeparator && !s.lastKey.isEmpty())
        return {source, lineAndColumn(json, error.offset), tr("expected ':' after the name \"%1\"").arg(s.lastKey)};
    QString message = tr("not valid JSON: %1").arg(error.errorString());
    if (error.error == QJsonParseError::IllegalNumber)
        message += tr(" (numbers must be finite and within the range of a double)");
    return {source, lineAndColumn(json, error.offset), message};
}

}  // namespace curves::io
