#pragma once
// JSON errors said as a person would. A syntax error: where in the document it is (the JSON path
// of the value before it) and what was expected there, e.g. `line 5, column 62: expected ',' or '}'
// after the value of "points" (curves[0].points)` for a missing comma, where Qt's parser says
// only "unterminated object". Errors it cannot place better keep Qt's wording.

#include "io/io_error.h"

#include <QByteArray>
#include <QJsonParseError>

#include <optional>

namespace curves::io {

[[nodiscard]] Error jsonSyntaxError(const QByteArray& json, const QJsonParseError& error, const QString& source);

// For well-formed JSON: the first name given twice in one object (Qt's parser keeps the last
// silently), as an error at its JSON path ("version: given twice in one object ...").
[[nodiscard]] std::optional<Error> jsonDuplicateName(const QByteArray& json, const QString& source);

// Before parsing, in one pass: the first place the text nests deeper than `maxDepth` or holds a
// string longer than `maxStringBytes` as written, as an error naming the limit, its line and
// column and its JSON path; such a text is refused before the parser spends memory on it.
[[nodiscard]] std::optional<Error> jsonLimitError(const QByteArray& json, const QString& source, int maxDepth,
                                                  qsizetype maxStringBytes);

}  // namespace curves::io
