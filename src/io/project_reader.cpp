#include "io/project_reader.h"

#include "io/json_syntax_error.h"
#include "io/project_fast_reader.h"

#include "engine/bezier_nodes.h"
#include "engine/piecewise_curve.h"
#include "engine/validate.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLocale>
#include <QStringList>

#include <cmath>
#include <initializer_list>

namespace curves::io {

namespace {

using engine::Vec3;

QString tr(const char* text)
{
    return QCoreApplication::translate("ProjectReader", text);
}

// "polynomial, function, ..., bspline": the names the engine reads, in its order
QString kindNames()
{
    QStringList names;
    for (engine::CurveKind k : engine::allCurveKinds)
        names << QString::fromLatin1(engine::kindName(k).data(), qsizetype(engine::kindName(k).size()));
    return names.join(QStringLiteral(", "));
}

// "\"uniform\", \"chordal\" or \"centripetal\""
QString parameterizationNames()
{
    QStringList names;
    for (engine::Parameterization p : engine::allParameterizations)
        names << QStringLiteral("\"%1\"").arg(QString::fromLatin1(engine::parameterizationName(p).data(), qsizetype(engine::parameterizationName(p).size())));
    const QString last = names.takeLast();
    return names.join(QStringLiteral(", ")) + tr(" or ") + last;
}

// Thrown inside the reader only, caught in readProject: the module returns values.
struct Failure {
    QString location, message;
};

QString describe(const QJsonValue& v)
{
    switch (v.type()) {
    case QJsonValue::String: {
        QString s = v.toString();
        if (s.size() > 40)
            s = s.left(37) + QStringLiteral("...");
        return QLatin1Char('"') + s + QLatin1Char('"');
    }
    case QJsonValue::Double: return QString::number(v.toDouble(), 'g', QLocale::FloatingPointShortest);
    case QJsonValue::Bool: return v.toBool() ? QStringLiteral("true") : QStringLiteral("false");
    case QJsonValue::Null: return QStringLiteral("null");
    case QJsonValue::Array: return tr("an array");
    case QJsonValue::Object: return tr("an object");
    case QJsonValue::Undefined: return tr("nothing");
    }
    return {};
}

QString index(const QString& path, qsizetype i)
{
    return path + QLatin1Char('[') + QString::number(i) + QLatin1Char(']');
}

QString member(const QString& path, const QString& key)
{
    return path.isEmpty() ? key : path + QLatin1Char('.') + key;
}

class Reader {
public:
    Reader(const QString& source, qint64 pointLimit) : m_source(source), m_pointLimit(pointLimit) {}

    LoadedProject read(const QJsonObject& root)
    {
        checkKeys(root, QString(), {"format", "version", "units", "title", "curves"});
        const QJsonValue format = root.value(QStringLiteral("format"));
        if (format.toString() != QStringLiteral("curve-designer"))
            throw Failure{QStringLiteral("format"), format.isUndefined()
                                                        ? tr("missing; a Curve Designer project has \"format\": \"curve-designer\"")
                                                        : tr("expected \"curve-designer\", got %1").arg(describe(format))};
        const QJsonValue version = root.value(QStringLiteral("version"));
        const double v = number(version, QStringLiteral("version"));
        if (v != std::floor(v) || v < 1)
            throw Failure{QStringLiteral("version"), tr("expected a whole number of at least 1, got %1").arg(describe(version))};
        if (v > supportedVersion)
            throw Failure{QStringLiteral("version"),
                          tr("version %1 is newer than this program reads (%2); please update Curve Designer")
                              .arg(describe(version)).arg(supportedVersion)};
        LoadedProject loaded;
        if (root.contains(QStringLiteral("units"))) {
            const QJsonValue u = root.value(QStringLiteral("units"));
            const auto units = model::unitsFromName(u.toString());
            if (!units)
                throw Failure{QStringLiteral("units"), tr("expected \"mm\", \"in\" or \"px\", got %1").arg(describe(u))};
            loaded.project.units = *units;
        }
        if (root.contains(QStringLiteral("title")))
            loaded.project.title = text(root.value(QStringLiteral("title")), QStringLiteral("title"));
        const QJsonValue curves = root.value(QStringLiteral("curves"));
        if (!curves.isArray())
            throw Failure{QStringLiteral("curves"), curves.isUndefined() ? tr("missing (a list of curves, possibly empty)")
                                                                        : tr("expected a list of curves, got %1").arg(describe(curves))};
        const QJsonArray list = curves.toArray();
        if (list.size() > maxCurves)
            throw Failure{QStringLiteral("curves"), tr("the project has %L1 curves; a file may hold at most %L2").arg(list.size()).arg(maxCurves)};
        for (qsizetype i = 0; i < list.size(); ++i)
            loaded.project.curves.push_back(curve(list.at(i), index(QStringLiteral("curves"), i), int(i)));
        loaded.warnings = m_warnings;
        return loaded;
    }

private:
    void checkKeys(const QJsonObject& o, const QString& path, std::initializer_list<const char*> known)
    {
        for (auto it = o.begin(); it != o.end(); ++it) {
            bool ok = false;
            for (const char* k : known)
                ok = ok || it.key() == QLatin1String(k);
            if (!ok)
                m_warnings << QStringLiteral("%1: %2unknown key \"%3\" ignored")
                                  .arg(m_source, path.isEmpty() ? QString() : path + QStringLiteral(": "), it.key());
        }
    }

    static double number(const QJsonValue& v, const QString& path)
    {
        if (!v.isDouble())
            throw Failure{path, v.isUndefined() ? tr("missing; expected a number") : tr("expected a finite number, got %1").arg(describe(v))};
        return v.toDouble();
    }

    static double coordinate(const QJsonValue& v, const QString& path)
    {
        const double x = number(v, path);
        if (!(std::abs(x) <= maxCoordinate))
            throw Failure{path, tr("%1 is out of range: coordinates must lie within ±1e12").arg(describe(v))};
        return x;
    }

    static bool boolean(const QJsonValue& v, const QString& path)
    {
        if (!v.isBool())
            throw Failure{path, tr("expected true or false, got %1").arg(describe(v))};
        return v.toBool();
    }

    static QString text(const QJsonValue& v, const QString& path)
    {
        if (!v.isString())
            throw Failure{path, tr("expected a string, got %1").arg(describe(v))};
        const QString s = v.toString();
        if (s.size() > maxNameLength)
            throw Failure{path, tr("is %1 characters long; at most %2 are allowed").arg(s.size()).arg(maxNameLength)};
        return s;
    }

    // [x, y] or [x, y, z]; `dimension` is fixed by the first vector of a list.
    static Vec3 vector(const QJsonValue& v, const QString& path, int& dimension)
    {
        if (!v.isArray())
            throw Failure{path, tr("expected a point [x, y] or [x, y, z], got %1").arg(describe(v))};
        const QJsonArray a = v.toArray();
        if (a.size() != 2 && a.size() != 3)
            throw Failure{path, tr("expected 2 or 3 coordinates, got %1").arg(a.size())};
        if (dimension == 0)
            dimension = int(a.size());
        if (a.size() != dimension)
            throw Failure{path, tr("has %1 coordinates, but the curve's points have %2").arg(a.size()).arg(dimension)};
        Vec3 p = Vec3::Zero();
        for (qsizetype k = 0; k < a.size(); ++k)
            p[int(k)] = model::canonical(coordinate(a.at(k), index(path, k)));
        return p;
    }

    std::vector<Vec3> vectors(const QJsonValue& v, const QString& path, int& dimension)
    {
        if (!v.isArray())
            throw Failure{path, v.isUndefined() ? tr("missing; expected a list of points") : tr("expected a list of points, got %1").arg(describe(v))};
        const QJsonArray a = v.toArray();
        m_points += a.size();
        if (m_points > m_pointLimit)
            throw Failure{path, tr("the project has more than %L1 points in all, the most a file may hold").arg(m_pointLimit)};
        std::vector<Vec3> out;
        out.reserve(std::size_t(a.size()));
        for (qsizetype i = 0; i < a.size(); ++i)
            out.push_back(vector(a.at(i), index(path, i), dimension));
        return out;
    }

    engine::EndCondition endCondition(const QJsonValue& v, const QString& path, engine::CurveKind kind, int& dimension)
    {
        if (!v.isObject())
            throw Failure{path, tr("expected an object like {\"condition\": \"natural\"}, got %1").arg(describe(v))};
        const QJsonObject o = v.toObject();
        checkKeys(o, path, {"condition", "slope", "curl"});
        engine::EndCondition e;
        if (o.contains(QStringLiteral("curl")))
            e.curl = model::canonical(number(o.value(QStringLiteral("curl")), member(path, QStringLiteral("curl"))));
        const QJsonValue c = o.value(QStringLiteral("condition"));
        if (c.toString() == QStringLiteral("clamped"))
            e.type = engine::EndCondition::Type::Clamped;
        else if (c.toString() != QStringLiteral("natural"))
            throw Failure{member(path, QStringLiteral("condition")), tr("expected \"natural\" or \"clamped\", got %1").arg(describe(c))};
        const QJsonValue slope = o.value(QStringLiteral("slope"));
        if (slope.isUndefined()) {
            if (e.type == engine::EndCondition::Type::Clamped)
                throw Failure{member(path, QStringLiteral("slope")),
                              kind == engine::CurveKind::Function ? tr("missing; a clamped end needs its slope dy/dx")
                                                                  : tr("missing; a clamped end needs its derivative [dx, dy]")};
            return e;
        }
        if (kind == engine::CurveKind::Function)
            e.slope = model::canonical(number(slope, member(path, QStringLiteral("slope"))));
        else
            e.derivative = vector(slope, member(path, QStringLiteral("slope")), dimension);
        return e;
    }

    static std::vector<double> numbers(const QJsonValue& v, const QString& path)
    {
        if (!v.isArray())
            throw Failure{path, tr("expected a list of numbers, got %1").arg(describe(v))};
        const QJsonArray a = v.toArray();
        std::vector<double> out;
        out.reserve(std::size_t(a.size()));
        for (qsizetype i = 0; i < a.size(); ++i)
            out.push_back(model::canonical(number(a.at(i), index(path, i))));
        return out;
    }

    model::CurveStyle style(const QJsonValue& v, const QString& path)
    {
        if (!v.isObject())
            throw Failure{path, tr("expected an object like {\"color\": \"#1f77b4\", \"width\": 0.35}, got %1").arg(describe(v))};
        const QJsonObject o = v.toObject();
        checkKeys(o, path, {"color", "width"});
        model::CurveStyle s;
        if (o.contains(QStringLiteral("color"))) {
            const QJsonValue c = o.value(QStringLiteral("color"));
            s.color = QColor::fromString(c.toString());
            if (!c.isString() || !s.color.isValid() || s.color.alpha() != 255)
                throw Failure{member(path, QStringLiteral("color")), tr("expected a colour like \"#1f77b4\", got %1").arg(describe(c))};
        }
        if (o.contains(QStringLiteral("width"))) {
            s.width = number(o.value(QStringLiteral("width")), member(path, QStringLiteral("width")));
            if (!(s.width > 0 && s.width <= maxStrokeWidth))
                throw Failure{member(path, QStringLiteral("width")), tr("must be more than 0 and at most %1, got %2").arg(maxStrokeWidth).arg(s.width)};
        }
        return s;
    }

    model::CurveData curve(const QJsonValue& v, const QString& path, int row)
    {
        if (!v.isObject())
            throw Failure{path, tr("expected a curve object, got %1").arg(describe(v))};
        const QJsonObject o = v.toObject();
        checkKeys(o, path, {"name", "kind", "closed", "dimension", "parameterization", "tension", "start", "end",
                            "points", "tangents", "directions", "tensions", "nodes", "style", "visible", "locked"});
        model::CurveData c;
        auto field = [&](const char* key) { return member(path, QLatin1String(key)); };
        auto has = [&](const char* key) { return o.contains(QLatin1String(key)); };
        auto get = [&](const char* key) { return o.value(QLatin1String(key)); };
        c.name = has("name") ? text(get("name"), field("name")) : tr("Curve %1").arg(row + 1);
        const QJsonValue kind = get("kind");
        const auto k = engine::kindFromName(kind.toString().toStdString());
        if (!kind.isString() || !k)
            throw Failure{field("kind"), kind.isUndefined() ? tr("missing; expected one of %1").arg(kindNames())
                                                            : tr("unknown kind %1; expected one of %2").arg(describe(kind), kindNames())};
        engine::CurveSpec& spec = c.spec;
        spec.kind = *k;
        int dimension = 0;
        if (has("dimension")) {
            const double d = number(get("dimension"), field("dimension"));
            if (d != 2 && d != 3)
                throw Failure{field("dimension"), tr("expected 2 or 3, got %1").arg(describe(get("dimension")))};
            dimension = int(d);
        }
        spec.points = vectors(get("points"), field("points"), dimension);
        // a Hobby spline's tangents are directions (zero where free); each kind reads its own key
        const char* tangentKey = engine::takesGivenDirections(spec.kind) ? "directions" : "tangents";
        for (const char* key : {"tangents", "directions"})
            if (has(key)) {
                std::vector<Vec3> read = vectors(get(key), field(key), dimension);
                if (std::string_view(key) == tangentKey)
                    spec.tangents = std::move(read);
            }
        if (has("tensions"))
            spec.tensions = numbers(get("tensions"), field("tensions"));
        if (has("start"))
            spec.start = endCondition(get("start"), field("start"), spec.kind, dimension);
        if (has("end"))
            spec.end = endCondition(get("end"), field("end"), spec.kind, dimension);
        spec.dimension = dimension == 0 ? 2 : dimension;
        if (has("closed"))
            spec.closed = boolean(get("closed"), field("closed"));
        if (has("parameterization")) {
            const auto p = engine::parameterizationFromName(get("parameterization").toString().toStdString());
            if (!p)
                throw Failure{field("parameterization"), tr("expected %1, got %2").arg(parameterizationNames(), describe(get("parameterization")))};
            spec.parameterization = *p;
        }
        if (has("tension"))
            spec.tension = model::canonical(number(get("tension"), field("tension")));
        if (has("nodes") && spec.kind == engine::CurveKind::Bezier)
            spec.nodes = nodeTypes(get("nodes"), field("nodes"), spec);
        engine::fitNodes(spec);  // all corners: no list, as the document keeps it
        if (has("style"))
            c.style = style(get("style"), field("style"));
        if (has("visible"))
            c.visible = boolean(get("visible"), field("visible"));
        if (has("locked"))
            c.locked = boolean(get("locked"), field("locked"));
        return c;
    }

    // One letter per anchor, as Inkscape's sodipodi:nodetypes: "cszc".
    static std::vector<engine::NodeType> nodeTypes(const QJsonValue& v, const QString& path, const engine::CurveSpec& spec)
    {
        const int anchors = engine::anchorCount(spec);
        if (!v.isString())
            throw Failure{path, tr("expected a string of node letters like \"csz\", got %1").arg(describe(v))};
        const QString letters = v.toString();
        if (letters.size() != anchors)
            throw Failure{path, tr("a Bézier curve of %1 points has %2 nodes, got %3 letters").arg(spec.points.size()).arg(anchors).arg(letters.size())};
        std::vector<engine::NodeType> types;
        types.reserve(std::size_t(anchors));
        for (qsizetype i = 0; i < letters.size(); ++i) {
            const QChar letter = letters.at(i);
            const auto type = letter.unicode() < 128 ? engine::nodeFromLetter(char(letter.unicode())) : std::nullopt;
            if (!type)
                throw Failure{index(path, i), tr("expected c (corner), s (smooth) or z (symmetric), got \"%1\"").arg(letter)};
            types.push_back(*type);
        }
        return types;
    }

    QString m_source;
    qint64 m_pointLimit;
    QStringList m_warnings;
    qint64 m_points = 0;
};

}  // namespace

std::variant<LoadedProject, Error> readProject(const QByteArray& json, const QString& source, qint64 pointLimit)
{
    if (auto project = readWellFormedProject(std::string_view(json.constData(), std::size_t(json.size())), pointLimit))
        return LoadedProject{std::move(*project), {}};
    return readProjectThoroughly(json, source, pointLimit);
}

std::variant<LoadedProject, Error> readProjectThoroughly(const QByteArray& json, const QString& source, qint64 pointLimit)
{
    if (json.trimmed().isEmpty())
        return Error{source, QString(), tr("the file is empty")};
    if (auto tooLarge = jsonLimitError(json, source, maxNestingDepth, maxStringBytes))
        return *tooLarge;
    QJsonParseError parseError;
    const QJsonDocument doc = QJsonDocument::fromJson(json, &parseError);
    if (parseError.error != QJsonParseError::NoError)
        return jsonSyntaxError(json, parseError, source);
    if (auto duplicate = jsonDuplicateName(json, source))
        return *duplicate;
    if (!doc.isObject())
        return Error{source, QString(), tr("expected a JSON object with \"format\": \"curve-designer\"")};
    try {
        return Reader(source, pointLimit).read(doc.object());
    } catch (const Failure& f) {
        return Error{source, f.location, f.message};
    }
}

std::optional<Error> firstUnsolvableCurve(const model::Project& project, const QString& source)
{
    for (std::size_t i = 0; i < project.curves.size(); ++i) {
        const engine::BuildResult r = engine::PiecewiseCurve::build(project.curves[i].spec);
        if (const auto* e = std::get_if<engine::SpecError>(&r)) {
            const QString path = QStringLiteral("curves[%1]").arg(i);
            return Error{source, e->field.empty() ? path : path + QLatin1Char('.') + QString::fromStdString(e->field),
                         QString::fromStdString(e->message)};
        }
    }
    return std::nullopt;
}

}  // namespace curves::io
