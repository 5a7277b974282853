#include "io/project_fast_reader.h"

#include "io/project_reader.h"

#include "engine/bezier_nodes.h"

#include <QCoreApplication>
#include <QJsonArray>
#include <QJsonDocument>

#include <charconv>
#include <cmath>

namespace curves::io {

namespace {

using engine::Vec3;

struct Bail {};  // the fast path gives up: the full reader takes over

[[noreturn]] void bail()
{
    throw Bail{};
}

bool isDigit(char c)
{
    return c >= '0' && c <= '9';
}

class Parser {
public:
    Parser(const char* begin, const char* end) : m_p(begin), m_end(end) {}

    [[nodiscard]] const char* position() const noexcept { return m_p; }
    void seek(const char* at) noexcept { m_p = at; }

    void skipSpace()
    {
        while (m_p < m_end && (*m_p == ' ' || *m_p == '\n' || *m_p == '\r' || *m_p == '\t'))
            ++m_p;
    }
    [[nodiscard]] bool atEnd()
    {
        skipSpace();
        return m_p == m_end;
    }
    void expect(char c)
    {
        skipSpace();
        if (m_p == m_end || *m_p != c)
            bail();
        ++m_p;
    }
    [[nodiscard]] bool accept(char c)
    {
        skipSpace();
        if (m_p == m_end || *m_p != c)
            return false;
        ++m_p;
        return true;
    }
    [[nodiscard]] char peek()
    {
        skipSpace();
        return m_p == m_end ? '\0' : *m_p;
    }

    // A JSON number in the strict grammar, as the nearest double (out of range: give up).
    double number()
    {
        skipSpace();
        const char* start = m_p;
        if (m_p < m_end && *m_p == '-')
            ++m_p;
        if (m_p == m_end)
            bail();
        if (*m_p == '0')
            ++m_p;
        else if (isDigit(*m_p))
            digits();
        else
            bail();
        if (m_p < m_end && *m_p == '.') {
            ++m_p;
            digits();
        }
        if (m_p < m_end && (*m_p == 'e' || *m_p == 'E')) {
            ++m_p;
            if (m_p < m_end && (*m_p == '+' || *m_p == '-'))
                ++m_p;
            digits();
        }
        double v = 0.0;
        const auto result = std::from_chars(start, m_p, v);
        if (result.ec != std::errc() || result.ptr != m_p)
            bail();
        return v;
    }

    // The text between a string's quotes as written: escapes and all.
    std::string_view rawString()
    {
        expect('"');
        const char* start = m_p;
        for (;; ++m_p) {
            if (m_p == m_end)
                bail();
            const auto c = static_cast<unsigned char>(*m_p);
            if (c == '"')
                break;
            if (c < 0x20)
                bail();
            if (c == '\\' && ++m_p == m_end)
                bail();
        }
        const std::string_view raw(start, std::size_t(m_p - start));
        if (qsizetype(raw.size()) >= maxStringBytes - 1)  // the full reader's limit, with room for how it counts
            bail();
        ++m_p;
        return raw;
    }

    // Plain ASCII directly; escapes and other scripts decoded by Qt's own parser, so that every
    // string reads exactly as the full reader reads it.
    QString string()
    {
        const std::string_view raw = rawString();
        bool plain = true;
        for (const char c : raw)
            plain = plain && c != '\\' && static_cast<unsigned char>(c) < 0x80;
        if (plain)
            return QString::fromLatin1(raw.data(), qsizetype(raw.size()));
        const QByteArray wrapped = "[\"" + QByteArray(raw.data(), qsizetype(raw.size())) + "\"]";
        QJsonParseError error;
        const QJsonDocument doc = QJsonDocument::fromJson(wrapped, &error);
        if (error.error != QJsonParseError::NoError || !doc.isArray() || doc.array().size() != 1 || !doc.array().at(0).isString())
            bail();
        return doc.array().at(0).toString();
    }

    bool boolean()
    {
        skipSpace();
        if (literal("true"))
            return true;
        if (literal("false"))
            return false;
        bail();
    }

    // Any JSON value, checked and passed over, with `open` containers around it. Objects only at
    // the top (a deferred end condition, read properly later): a nested one might repeat a key,
    // which the full reader refuses and this parser does not track.
    void skipValue(int open)
    {
        const char c = peek();
        if ((c == '{' || c == '[') && open + 1 > maxNestingDepth)
            bail();
        switch (c) {
        case '{':
            if (open != curveDepth)
                bail();
            expect('{');
            if (accept('}'))
                return;
            do {
                rawString();
                expect(':');
                skipValue(open + 1);
            } while (accept(','));
            expect('}');
            return;
        case '[':
            expect('[');
            if (accept(']'))
                return;
            do
                skipValue(open + 1);
            while (accept(','));
            expect(']');
            return;
        case '"': rawString(); return;
        case 't':
        case 'f': boolean(); return;
        case 'n':
            if (!literal("null"))
                bail();
            return;
        default: number(); return;
        }
    }
    static constexpr int curveDepth = 3;  // a curve's values lie within the root, the list and the curve

    // The members of an object: calls member(key) with the parser before each value, which it
    // must read. Keys are plain ASCII (anything else is unknown to the format anyway).
    template <typename Member>
    void members(Member&& member)
    {
        expect('{');
        if (accept('}'))
            return;
        do {
            const std::string_view key = rawString();
            expect(':');
            member(key);
        } while (accept(','));
        expect('}');
    }

private:
    void digits()
    {
        if (m_p == m_end || !isDigit(*m_p))
            bail();
        while (m_p < m_end && isDigit(*m_p))
            ++m_p;
    }
    bool literal(std::string_view word)
    {
        if (std::size_t(m_end - m_p) < word.size() || std::string_view(m_p, word.size()) != word)
            return false;
        m_p += word.size();
        return true;
    }

    const char* m_p;
    const char* m_end;
};

// Each key of an object once: the index of `key` in `known`, marked as seen; unknown or repeated
// keys give up (the full reader warns about the first and refuses the second).
template <std::size_t N>
std::size_t claim(std::string_view key, const std::string_view (&known)[N], unsigned& seen)
{
    for (std::size_t k = 0; k < N; ++k) {
        if (key == known[k]) {
            if (seen & (1u << k))
                bail();
            seen |= 1u << k;
            return k;
        }
    }
    bail();
}

class ProjectParser {
public:
    ProjectParser(std::string_view json, qint64 pointLimit) : m_in(json.data(), json.data() + json.size()), m_pointLimit(pointLimit) {}

    model::Project read()
    {
        model::Project project;
        static constexpr std::string_view keys[] = {"format", "version", "units", "title", "curves"};
        unsigned seen = 0;
        m_in.members([&](std::string_view key) {
            switch (claim(key, keys, seen)) {
            case 0:
                if (m_in.string() != QLatin1String("curve-designer"))
                    bail();
                break;
            case 1: {
                const double v = m_in.number();
                if (v != std::floor(v) || v < 1 || v > supportedVersion)
                    bail();
                break;
            }
            case 2: {
                const auto units = model::unitsFromName(m_in.string());
                if (!units)
                    bail();
                project.units = *units;
                break;
            }
            case 3: project.title = text(); break;
            default: curves(project.curves);
            }
        });
        if ((seen & 0b10011) != 0b10011 || !m_in.atEnd())  // format, version and curves are required
            bail();
        return project;
    }

private:
    QString text()
    {
        QString s = m_in.string();
        if (s.size() > maxNameLength)
            bail();
        return s;
    }

    static double coordinate(double x)
    {
        if (!(std::abs(x) <= maxCoordinate))
            bail();
        return model::canonical(x);
    }

    // [x, y] or [x, y, z]; every vector of a curve has the same count, which `dimension` keeps.
    Vec3 vector(int& dimension)
    {
        m_in.expect('[');
        Vec3 p = Vec3::Zero();
        p.x() = coordinate(m_in.number());
        m_in.expect(',');
        p.y() = coordinate(m_in.number());
        int count = 2;
        if (m_in.accept(',')) {
            p.z() = coordinate(m_in.number());
            count = 3;
        }
        m_in.expect(']');
        if (dimension == 0)
            dimension = count;
        if (count != dimension)
            bail();
        return p;
    }

    std::vector<Vec3> vectors(int& dimension)
    {
        std::vector<Vec3> out;
        m_in.expect('[');
        if (m_in.accept(']'))
            return out;
        do
            out.push_back(vector(dimension));
        while (m_in.accept(','));
        m_in.expect(']');
        m_points += qint64(out.size());
        if (m_points > m_pointLimit)
            bail();
        return out;
    }

    std::vector<double> numbers()
    {
        std::vector<double> out;
        m_in.expect('[');
        if (m_in.accept(']'))
            return out;
        do
            out.push_back(model::canonical(m_in.number()));
        while (m_in.accept(','));
        m_in.expect(']');
        return out;
    }

    engine::EndCondition endCondition(engine::CurveKind kind, int& dimension)
    {
        static constexpr std::string_view keys[] = {"condition", "slope", "curl"};
        engine::EndCondition e;
        unsigned seen = 0;
        m_in.members([&](std::string_view key) {
            const std::size_t k = claim(key, keys, seen);
            if (k == 2) {
                e.curl = model::canonical(m_in.number());
            } else if (k == 0) {
                const QString c = m_in.string();
                if (c == QLatin1String("clamped"))
                    e.type = engine::EndCondition::Type::Clamped;
                else if (c != QLatin1String("natural"))
                    bail();
            } else if (kind == engine::CurveKind::Function) {
                e.slope = model::canonical(m_in.number());
            } else {
                e.derivative = vector(dimension);
            }
        });
        // a condition is required; a clamped end needs its slope
        if (!(seen & 1u) || (e.type == engine::EndCondition::Type::Clamped && !(seen & 2u)))
            bail();
        return e;
    }

    model::CurveStyle style()
    {
        static constexpr std::string_view keys[] = {"color", "width"};
        model::CurveStyle s;
        unsigned seen = 0;
        m_in.members([&](std::string_view key) {
            if (claim(key, keys, seen) == 0) {
                s.color = QColor::fromString(m_in.string());
                if (!s.color.isValid() || s.color.alpha() != 255)
                    bail();
            } else {
                s.width = m_in.number();
                if (!(s.width > 0 && s.width <= maxStrokeWidth))
                    bail();
            }
        });
        return s;
    }

    std::vector<engine::NodeType> nodeTypes(const engine::CurveSpec& spec)
    {
        const QString letters = m_in.string();
        if (letters.size() != engine::anchorCount(spec))
            bail();
        std::vector<engine::NodeType> types;
        types.reserve(std::size_t(letters.size()));
        for (const QChar letter : letters) {
            const auto type = letter.unicode() < 128 ? engine::nodeFromLetter(char(letter.unicode())) : std::nullopt;
            if (!type)
                bail();
            types.push_back(*type);
        }
        return types;
    }

    model::CurveData curve(int row)
    {
        enum Key { Name, Kind, Closed, Dimension, Parameterization, Tension, Start, End, Points, Tangents, Directions, Tensions, Nodes,
                   Style, Visible, Locked };
        static constexpr std::string_view keys[] = {"name", "kind", "closed", "dimension", "parameterization", "tension",
                                                    "start", "end", "points", "tangents", "directions", "tensions",
                                                    "nodes", "style", "visible", "locked"};
        std::vector<Vec3> tangents, directions;  // the kind, perhaps read later, says which it keeps
        model::CurveData c;
        engine::CurveSpec& spec = c.spec;
        int dimension = 0, declared = 0;
        // read once the kind and points are known, as the full reader reads them
        const char* deferred[3] = {nullptr, nullptr, nullptr};  // start, end, nodes
        unsigned seen = 0;
        m_in.members([&](std::string_view key) {
            switch (claim(key, keys, seen)) {
            case Name: c.name = text(); break;
            case Kind: {
                const auto k = engine::kindFromName(m_in.string().toStdString());
                if (!k)
                    bail();
                spec.kind = *k;
                break;
            }
            case Closed: spec.closed = m_in.boolean(); break;
            case Dimension: {
                const double d = m_in.number();
                if (d != 2 && d != 3)
                    bail();
                declared = int(d);
                break;
            }
            case Parameterization: {
                const auto p = engine::parameterizationFromName(m_in.string().toStdString());
                if (!p)
                    bail();
                spec.parameterization = *p;
                break;
            }
            case Tension: spec.tension = model::canonical(m_in.number()); break;
            case Start:
            case End:
            case Nodes:
                m_in.skipSpace();
                deferred[key == "start" ? 0 : key == "end" ? 1 : 2] = m_in.position();
                m_in.skipValue(Parser::curveDepth);
                break;
            case Points: spec.points = vectors(dimension); break;
            case Tangents: tangents = vectors(dimension); break;
            case Directions: directions = vectors(dimension); break;
            case Tensions: spec.tensions = numbers(); break;
            case Style: c.style = style(); break;
            case Visible: c.visible = m_in.boolean(); break;
            default: c.locked = m_in.boolean(); break;
            }
        });
        if (!(seen & (1u << Kind)) || !(seen & (1u << Points)))
            bail();
        spec.tangents = std::move(engine::takesGivenDirections(spec.kind) ? directions : tangents);
        const char* after = m_in.position();
        for (int k = 0; k < 2; ++k) {
            if (deferred[k]) {
                m_in.seek(deferred[k]);
                (k == 0 ? spec.start : spec.end) = endCondition(spec.kind, dimension);
            }
        }
        if (declared != 0 && dimension != 0 && declared != dimension)
            bail();
        spec.dimension = declared != 0 ? declared : dimension == 0 ? 2 : dimension;
        if (deferred[2]) {  // other kinds ignore their nodes, which must still be a string of valid UTF-8
            m_in.seek(deferred[2]);
            if (spec.kind == engine::CurveKind::Bezier)
                spec.nodes = nodeTypes(spec);
            else
                m_in.string();
        }
        m_in.seek(after);
        engine::fitNodes(spec);
        if (!(seen & (1u << Name)))
            c.name = QCoreApplication::translate("ProjectReader", "Curve %1").arg(row + 1);
        return c;
    }

    void curves(std::vector<model::CurveData>& out)
    {
        m_in.expect('[');
        if (m_in.accept(']'))
            return;
        do {
            if (qsizetype(out.size()) >= maxCurves)
                bail();
            out.push_back(curve(int(out.size())));
        } while (m_in.accept(','));
        m_in.expect(']');
    }

    Parser m_in;
    qint64 m_pointLimit;
    qint64 m_points = 0;
};

}  // namespace

std::optional<model::Project> readWellFormedProject(std::string_view json, qint64 pointLimit)
{
    try {
        return ProjectParser(json, pointLimit).read();
    } catch (const Bail&) {
        return std::nullopt;
    }
}

}  // namespace curves::io
