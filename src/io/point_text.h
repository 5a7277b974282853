#pragma once
// Points from delimited text (CSV, TSV, whitespace-separated columns), as File ▸ Import ▸ Points
// reads them: the layout detected from the text (delimiter, decimal comma, a header row) and
// open to change, the columns holding x, y and an optional z, curves told apart by blank lines or
// by a "curve" column (as --sample writes them). A line that gives no point is listed with its
// number and the reason, never dropped unsaid.

#include "engine/curve_spec.h"
#include "io/io_error.h"
#include "model/project.h"

#include <QString>
#include <QStringList>

#include <variant>
#include <vector>

namespace curves::io {

struct TextLayout {
    enum class Delimiter { Comma, Semicolon, Tab, Spaces };
    Delimiter delimiter = Delimiter::Comma;
    bool decimalComma = false;  // "1,5" is 1.5 (never with the comma as delimiter)
    bool header = false;        // the first line that is not blank names the columns
    friend bool operator==(const TextLayout&, const TextLayout&) = default;
};
// From the first lines: the delimiter that splits them into the same number of fields, then
// whether numbers there use a decimal comma and whether the first line is names, not numbers.
[[nodiscard]] TextLayout detectLayout(const QString& text);

struct TextTable {
    struct Row {
        int line = 0;        // from 1
        QStringList fields;  // none for a blank line
    };
    QStringList header;  // the column names, or none
    std::vector<Row> rows;
    int columnCount = 0;  // the most fields of a row (or of the header)
};
[[nodiscard]] TextTable splitTable(const QString& text, const TextLayout& layout);

struct TextColumns {
    int x = 0, y = 1;
    int z = -1;      // -1: a plane curve
    int curve = -1;  // a column whose value changes where a new curve starts; -1: blank lines do
    friend bool operator==(const TextColumns&, const TextColumns&) = default;
};
// The columns a header names x, y, z and curve (in any case), else x and y the first two.
[[nodiscard]] TextColumns detectColumns(const TextTable& table);

struct ImportedPoints {
    struct Curve {
        QString name;  // the curve column's value, or empty
        std::vector<engine::Vec3> points;
    };
    struct Skipped {
        int line = 0;
        QString why;
        bool comment = false;  // a line starting with '#': listed, but no error
    };
    std::vector<Curve> curves;  // each with at least one point
    std::vector<Skipped> skipped;
    qint64 pointCount = 0;
};
// Every row's point, grouped into curves. Stops with a skipped entry saying so after
// `pointLimit` points (the project loader's limit).
[[nodiscard]] ImportedPoints pointsFromTable(const TextTable& table, const TextColumns& columns, const TextLayout& layout,
                                             qint64 pointLimit = 10'000'000);

// The imported points as curves of `kind`: named by the curve column where it names them (not
// by bare numbers, as --sample's indices), else "Points N"; 3-D where some z is not 0; a point
// repeated on the next line kept once (a zero knot interval solves no chordal spline).
[[nodiscard]] std::vector<model::CurveData> curvesFromPoints(const ImportedPoints& points, engine::CurveKind kind);

inline constexpr qint64 maxPointFileBytes = qint64(1) << 30;  // 1 GiB: a points file larger is refused

// A points file's text (UTF-8), refused when unreadable or over maxPointFileBytes.
[[nodiscard]] std::variant<QString, Error> readPointsText(const QString& path);

// A whole file read as the command line's --import does: every line must give a point (or be
// blank, a comment or the header), else the first that does not is the error.
[[nodiscard]] std::variant<std::vector<model::CurveData>, Error> importPointsFile(const QString& path, engine::CurveKind kind);

}  // namespace curves::io
