#include "io/point_text.h"

#include "io/project_reader.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>
#include <QLocale>
#include <QRegularExpression>

#include <algorithm>
#include <array>
#include <iterator>
#include <cmath>
#include <optional>

namespace curves::io {

namespace {

QString tr(const char* text)
{
    return QCoreApplication::translate("PointText", text);
}

constexpr int linesLookedAt = 50;  // detection reads no further

QStringList linesOf(const QString& text)
{
    QStringList lines = text.split(QLatin1Char('\n'));
    for (QString& l : lines)
        if (l.endsWith(QLatin1Char('\r')))
            l.chop(1);
    return lines;
}

bool isBlank(const QString& line)
{
    return line.trimmed().isEmpty();
}

QString unquoted(QString field)
{
    field = field.trimmed();
    if (field.size() >= 2 && field.front() == QLatin1Char('"') && field.back() == QLatin1Char('"'))
        field = field.mid(1, field.size() - 2).replace(QStringLiteral("\"\""), QStringLiteral("\""));
    return field;
}

QStringList fieldsOf(const QString& line, TextLayout::Delimiter delimiter)
{
    static const QRegularExpression spaces(QStringLiteral("\\s+"));
    QStringList fields;
    switch (delimiter) {
    case TextLayout::Delimiter::Comma: fields = line.split(QLatin1Char(',')); break;
    case TextLayout::Delimiter::Semicolon: fields = line.split(QLatin1Char(';')); break;
    case TextLayout::Delimiter::Tab: fields = line.split(QLatin1Char('\t')); break;
    case TextLayout::Delimiter::Spaces: return line.trimmed().split(spaces, Qt::SkipEmptyParts);
    }
    for (QString& f : fields)
        f = unquoted(f);
    return fields;
}

std::optional<double> numberIn(const QString& field, bool decimalComma)
{
    bool ok = false;
    const double v = QLocale::c().toDouble(decimalComma ? QString(field).replace(QLatin1Char(','), QLatin1Char('.')) : field, &ok);
    if (!ok || !std::isfinite(v))
        return std::nullopt;
    return v;
}

bool allNumbers(const QStringList& fields, bool decimalComma)
{
    return !fields.isEmpty() &&
           std::all_of(fields.begin(), fields.end(), [decimalComma](const QString& f) { return numberIn(f, decimalComma).has_value(); });
}

bool isComment(const QString& line)
{
    return line.trimmed().startsWith(QLatin1Char('#'));
}

}  // namespace

TextLayout detectLayout(const QString& text)
{
    QStringList sample;
    for (const QString& line : linesOf(text)) {
        if (!isBlank(line) && !isComment(line))
            sample << line;
        if (sample.size() >= linesLookedAt)
            break;
    }
    TextLayout layout;
    if (sample.isEmpty())
        return layout;
    // the first delimiter that splits the lines after the first (a header may differ) alike, into 2 or more fields
    const std::array candidates{std::pair(QLatin1Char('\t'), TextLayout::Delimiter::Tab),
                                std::pair(QLatin1Char(';'), TextLayout::Delimiter::Semicolon),
                                std::pair(QLatin1Char(','), TextLayout::Delimiter::Comma)};
    layout.delimiter = TextLayout::Delimiter::Spaces;
    const QStringList body = sample.size() > 1 ? sample.mid(1) : sample;
    for (const auto& [character, delimiter] : candidates) {
        // the count most lines share (a stray bad line must not decide)
        std::vector<qsizetype> counts;
        for (const QString& l : body)
            counts.push_back(l.count(character));
        std::sort(counts.begin(), counts.end());
        const qsizetype typical = counts[counts.size() / 2];
        const auto agreeing = std::count(counts.begin(), counts.end(), typical);
        if (typical > 0 && 2 * agreeing > qsizetype(counts.size())) {
            layout.delimiter = delimiter;
            break;
        }
    }
    if (layout.delimiter != TextLayout::Delimiter::Comma) {
        // "1,5" where a number is wanted: a decimal comma (a European spreadsheet's CSV)
        static const QRegularExpression decimal(QStringLiteral("^[-+]?\\d+,\\d+([eE][-+]?\\d+)?$"));
        for (const QString& line : body)
            for (const QString& f : fieldsOf(line, layout.delimiter))
                if (decimal.match(f).hasMatch())
                    layout.decimalComma = true;
    }
    // names over numbers: the first line has fewer numbers than the second
    const auto numbers = [&layout](const QString& line) {
        const QStringList fields = fieldsOf(line, layout.delimiter);
        return std::count_if(fields.begin(), fields.end(), [&layout](const QString& f) { return numberIn(f, layout.decimalComma).has_value(); });
    };
    const bool firstAllNumbers = allNumbers(fieldsOf(sample.front(), layout.delimiter), layout.decimalComma);
    layout.header = !firstAllNumbers && (sample.size() == 1 || numbers(sample.front()) < numbers(sample[1]));
    return layout;
}

TextTable splitTable(const QString& text, const TextLayout& layout)
{
    TextTable table;
    const QStringList lines = linesOf(text);
    bool headerTaken = !layout.header;
    for (qsizetype i = 0; i < lines.size(); ++i) {
        const QString& line = lines[i];
        if (i == lines.size() - 1 && line.isEmpty())
            break;  // the final newline ends the last line, not a blank one
        TextTable::Row row{int(i + 1), {}};
        if (!isBlank(line))
            row.fields = fieldsOf(line, layout.delimiter);
        if (!headerTaken && !row.fields.isEmpty() && !isComment(line)) {
            table.header = row.fields;
            headerTaken = true;
            table.columnCount = std::max(table.columnCount, int(row.fields.size()));
            continue;
        }
        table.columnCount = std::max(table.columnCount, int(row.fields.size()));
        table.rows.push_back(std::move(row));
    }
    return table;
}

TextColumns detectColumns(const TextTable& table)
{
    TextColumns c;
    const auto named = [&table](const char* name) {
        for (qsizetype i = 0; i < table.header.size(); ++i)
            if (table.header[i].trimmed().compare(QLatin1String(name), Qt::CaseInsensitive) == 0)
                return int(i);
        return -1;
    };
    if (named("x") >= 0 && named("y") >= 0) {
        c.x = named("x");
        c.y = named("y");
        c.z = named("z");
        c.curve = named("curve");
        return c;
    }
    if (table.header.isEmpty() && table.columnCount == 3)
        c.z = 2;  // x y z, as point clouds and CAD exports list them
    return c;
}

ImportedPoints pointsFromTable(const TextTable& table, const TextColumns& columns, const TextLayout& layout, qint64 pointLimit)
{
    ImportedPoints out;
    const int needed = std::max({columns.x, columns.y, columns.z, columns.curve}) + 1;
    const auto columnName = [&table](int c) {
        return c < table.header.size() ? QStringLiteral("%1 (\"%2\")").arg(c + 1).arg(table.header[c]) : QString::number(c + 1);
    };
    bool breakBefore = true;  // the next point starts a curve
    for (const TextTable::Row& row : table.rows) {
        if (row.fields.isEmpty()) {
            breakBefore = breakBefore || columns.curve < 0;  // blank lines part curves unless a column does
            continue;
        }
        if (row.fields.front().startsWith(QLatin1Char('#'))) {
            out.skipped.push_back({row.line, tr("a comment"), true});
            continue;
        }
        if (row.fields.size() < needed) {
            out.skipped.push_back({row.line, tr("expected at least %1 columns, got %2").arg(needed).arg(row.fields.size())});
            continue;
        }
        engine::Vec3 p = engine::Vec3::Zero();
        QString why;
        for (const auto& [column, axis] : {std::pair(columns.x, 0), std::pair(columns.y, 1), std::pair(columns.z, 2)}) {
            if (column < 0)
                continue;
            const QString& f = row.fields[column];
            const auto v = numberIn(f, layout.decimalComma);
            if (v && std::abs(*v) <= maxCoordinate)
                p[axis] = *v;
            else if (why.isEmpty())
                why = v ? tr("column %1 is beyond ±1e12: \"%2\"").arg(columnName(column), f.left(40))
                        : tr("column %1 is not a number: \"%2\"").arg(columnName(column), f.left(40));
        }
        if (!why.isEmpty()) {
            out.skipped.push_back({row.line, why});
            continue;
        }
        if (out.pointCount >= pointLimit) {
            out.skipped.push_back({row.line, tr("more than %1 points: the rest is not read").arg(pointLimit)});
            break;
        }
        const QString name = columns.curve >= 0 ? row.fields[columns.curve] : QString();
        if (breakBefore || out.curves.empty() || (columns.curve >= 0 && name != out.curves.back().name))
            out.curves.push_back({name, {}});
        breakBefore = false;
        out.curves.back().points.push_back(p);
        ++out.pointCount;
    }
    return out;
}

std::vector<model::CurveData> curvesFromPoints(const ImportedPoints& points, engine::CurveKind kind)
{
    std::vector<model::CurveData> curves;
    for (const ImportedPoints::Curve& c : points.curves) {
        model::CurveData d;
        bool bare = false;
        (void)QLocale::c().toDouble(c.name, &bare);
        d.name = !c.name.isEmpty() && !bare ? c.name : tr("Points %1").arg(curves.size() + 1);
        d.spec.kind = kind;
        if (kind == engine::CurveKind::CatmullRom)  // as a new curve drawn in the window
            d.spec.parameterization = engine::Parameterization::Centripetal;
        // a point repeated at once (as --sample writes each joint twice) would give a zero knot interval
        std::unique_copy(c.points.begin(), c.points.end(), std::back_inserter(d.spec.points));
        const bool spatial = std::any_of(c.points.begin(), c.points.end(), [](const engine::Vec3& p) { return p.z() != 0.0; });
        d.spec.dimension = spatial && !engine::isGraphKind(kind) ? 3 : 2;
        if (d.spec.dimension == 2)
            for (engine::Vec3& p : d.spec.points)
                p.z() = 0.0;
        const std::size_t n = d.spec.points.size();
        if (kind == engine::CurveKind::Hermite)  // Catmull-Rom tangents to start from
            for (std::size_t i = 0; i < n; ++i) {
                const engine::Vec3& before = d.spec.points[i > 0 ? i - 1 : i];
                const engine::Vec3& after = d.spec.points[i + 1 < n ? i + 1 : i];
                d.spec.tangents.push_back(0.5 * (after - before));
            }
        curves.push_back(std::move(d));
    }
    return curves;
}

std::variant<QString, Error> readPointsText(const QString& path)
{
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error{path, QString(), tr("cannot be read: %1").arg(file.errorString())};
    if (file.size() > maxPointFileBytes)
        return Error{path, QString(), tr("is %1 bytes, more than the %2 a points file may have").arg(file.size()).arg(maxPointFileBytes)};
    return QString::fromUtf8(file.readAll());
}

std::variant<std::vector<model::CurveData>, Error> importPointsFile(const QString& path, engine::CurveKind kind)
{
    auto read = readPointsText(path);
    if (auto* e = std::get_if<Error>(&read))
        return std::move(*e);
    const QString& text = std::get<QString>(read);
    const TextLayout layout = detectLayout(text);
    const TextTable table = splitTable(text, layout);
    const ImportedPoints points = pointsFromTable(table, detectColumns(table), layout);
    for (const ImportedPoints::Skipped& s : points.skipped)
        if (!s.comment)
            return Error{path, tr("line %1").arg(s.line), s.why};
    if (points.curves.empty())
        return Error{path, QString(), tr("has no points: expected lines of numbers like \"1.5, 2\"")};
    return curvesFromPoints(points, kind);
}

}  // namespace curves::io
