#include "io/svg_path.h"

#include "engine/elliptic_arc.h"

#include <QCoreApplication>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>

namespace curves::io {

namespace {

using engine::Vec3;

QString tr(const char* text)
{
    return QCoreApplication::translate("SvgPath", text);
}

struct Failure {
    qsizetype offset;
    QString message;
};

// The grammar's tokens: numbers ("-1.5e3", ".5", "1.5.5" is two), flags, comma-whitespace.
class Tokens {
public:
    explicit Tokens(const QString& d) : m_d(d) {}

    void skipSeparators()
    {
        while (m_i < m_d.size() && (m_d[m_i].isSpace() || m_d[m_i] == QLatin1Char(',')))
            ++m_i;
    }
    [[nodiscard]] bool atEnd()
    {
        skipSeparators();
        return m_i >= m_d.size();
    }
    [[nodiscard]] bool atNumber()
    {
        skipSeparators();
        if (m_i >= m_d.size())
            return false;
        const QChar c = m_d[m_i];
        return c.isDigit() || c == QLatin1Char('.') || c == QLatin1Char('-') || c == QLatin1Char('+');
    }
    [[nodiscard]] QChar command()  // a null QChar where none is
    {
        skipSeparators();
        if (m_i < m_d.size() && QStringLiteral("MmLlHhVvCcSsQqTtAaZz").contains(m_d[m_i]))
            return m_d[m_i++];
        return {};
    }
    [[nodiscard]] qsizetype offset() const noexcept { return m_i; }

    double number()
    {
        skipSeparators();
        const qsizetype start = m_i;
        qsizetype i = m_i;
        const auto digits = [&] {
            const qsizetype from = i;
            while (i < m_d.size() && m_d[i].isDigit())
                ++i;
            return i > from;
        };
        if (i < m_d.size() && (m_d[i] == QLatin1Char('+') || m_d[i] == QLatin1Char('-')))
            ++i;
        bool any = digits();
        if (i < m_d.size() && m_d[i] == QLatin1Char('.')) {
            ++i;
            any = digits() || any;
        }
        if (!any)
            throw Failure{start, start < m_d.size() ? tr("expected a number, got \"%1\"").arg(m_d.mid(start, 1))
                                                    : tr("expected a number, got the end")};
        if (i < m_d.size() && (m_d[i] == QLatin1Char('e') || m_d[i] == QLatin1Char('E'))) {
            qsizetype j = i + 1;
            if (j < m_d.size() && (m_d[j] == QLatin1Char('+') || m_d[j] == QLatin1Char('-')))
                ++j;
            if (j < m_d.size() && m_d[j].isDigit()) {
                i = j;
                digits();
            }
        }
        bool ok = false;
        const double v = m_d.mid(start, i - start).toDouble(&ok);
        if (!ok || !std::isfinite(v))
            throw Failure{start, tr("expected a finite number, got \"%1\"").arg(m_d.mid(start, i - start))};
        m_i = i;
        return v;
    }
    bool flag()
    {
        skipSeparators();
        if (m_i < m_d.size() && (m_d[m_i] == QLatin1Char('0') || m_d[m_i] == QLatin1Char('1')))
            return m_d[m_i++] == QLatin1Char('1');
        throw Failure{m_i, m_i < m_d.size() ? tr("expected an arc flag 0 or 1, got \"%1\"").arg(m_d.mid(m_i, 1))
                                            : tr("expected an arc flag 0 or 1, got the end")};
    }

private:
    const QString& m_d;
    qsizetype m_i = 0;
};

// The subpaths as they are drawn: each segment appended as a cubic.
class Builder {
public:
    explicit Builder(double arcTolerance) : m_tolerance(arcTolerance) {}

    void moveTo(const Vec3& p)
    {
        finish();
        m_current = {{p}, false, false};
        m_start = m_at = p;
    }
    void cubicTo(const Vec3& c1, const Vec3& c2, const Vec3& p)
    {
        open();
        m_current.points.insert(m_current.points.end(), {c1, c2, p});
        m_at = p;
    }
    void lineTo(const Vec3& p) { cubicTo(m_at + (p - m_at) / 3.0, m_at + 2.0 * (p - m_at) / 3.0, p); }
    void quadTo(const Vec3& q, const Vec3& p) { cubicTo(m_at + 2.0 / 3.0 * (q - m_at), p + 2.0 / 3.0 * (q - p), p); }
    void arcTo(double rx, double ry, double degrees, bool large, bool sweep, const Vec3& p);
    void close()
    {
        open();
        if (m_at != m_start)
            lineTo(m_start);
        if (m_current.points.size() >= 4) {
            m_current.points.pop_back();  // the last anchor is the first again
            m_current.closed = true;
        }
        finish();
        m_current = {{m_start}, false, false};  // a command after Z starts at the same point
        m_at = m_start;
    }
    [[nodiscard]] const Vec3& at() const noexcept { return m_at; }
    std::vector<PathSubpath> take()
    {
        finish();
        return std::move(m_done);
    }

private:
    void open()
    {
        if (m_current.points.empty())
            m_current.points.push_back(m_at);
    }
    void finish()
    {
        if (m_current.points.size() >= 3)  // a lone moveto draws nothing
            m_done.push_back(std::move(m_current));
        m_current = {};
    }

    double m_tolerance;
    PathSubpath m_current;
    std::vector<PathSubpath> m_done;
    Vec3 m_start = Vec3::Zero(), m_at = Vec3::Zero();
};

// SVG 1.1 implementation notes F.6.5-F.6.6: the endpoint form to the centre form, radii enlarged
// when too small; then the engine's pieces within the tolerance (engine/elliptic_arc.h).
void Builder::arcTo(double rx, double ry, double degrees, bool large, bool sweep, const Vec3& p)
{
    if (p == m_at)
        return;  // an arc to its own start is omitted
    rx = std::abs(rx);
    ry = std::abs(ry);
    if (rx == 0.0 || ry == 0.0) {
        lineTo(p);
        return;
    }
    const double phi = degrees * std::numbers::pi / 180.0, cosPhi = std::cos(phi), sinPhi = std::sin(phi);
    const double dx = (m_at.x() - p.x()) / 2.0, dy = (m_at.y() - p.y()) / 2.0;
    const double x1 = cosPhi * dx + sinPhi * dy, y1 = -sinPhi * dx + cosPhi * dy;
    const double lambda = (x1 * x1) / (rx * rx) + (y1 * y1) / (ry * ry);
    if (lambda > 1.0) {
        rx *= std::sqrt(lambda);
        ry *= std::sqrt(lambda);
    }
    const double numerator = rx * rx * ry * ry - rx * rx * y1 * y1 - ry * ry * x1 * x1;
    const double denominator = rx * rx * y1 * y1 + ry * ry * x1 * x1;
    double factor = std::sqrt(std::max(0.0, numerator / denominator));
    if (large == sweep)
        factor = -factor;
    const double cx1 = factor * rx * y1 / ry, cy1 = -factor * ry * x1 / rx;
    const double cx = cosPhi * cx1 - sinPhi * cy1 + (m_at.x() + p.x()) / 2.0;
    const double cy = sinPhi * cx1 + cosPhi * cy1 + (m_at.y() + p.y()) / 2.0;
    const auto angle = [](double ux, double uy, double vx, double vy) { return std::atan2(ux * vy - uy * vx, ux * vx + uy * vy); };
    const double theta = angle(1, 0, (x1 - cx1) / rx, (y1 - cy1) / ry);
    double delta = angle((x1 - cx1) / rx, (y1 - cy1) / ry, (-x1 - cx1) / rx, (-y1 - cy1) / ry);
    if (!sweep && delta > 0)
        delta -= 2.0 * std::numbers::pi;
    else if (sweep && delta < 0)
        delta += 2.0 * std::numbers::pi;
    const engine::EllipticArc arc{Vec3(cx, cy, 0.0), Vec3(rx * cosPhi, rx * sinPhi, 0.0), Vec3(-ry * sinPhi, ry * cosPhi, 0.0),
                                  theta, delta};
    const std::vector<engine::CubicBezier> pieces = engine::arcCubics(arc, m_tolerance);
    for (std::size_t j = 0; j < pieces.size(); ++j)
        cubicTo(pieces[j].c1, pieces[j].c2, j + 1 == pieces.size() ? p : pieces[j].p3);  // ends exactly where asked
    m_current.hasArcs = true;
}

}  // namespace

std::variant<std::vector<PathSubpath>, PathDataError> parsePathData(const QString& d, double arcTolerance)
{
    Tokens in(d);
    Builder out(arcTolerance);
    try {
        QChar command;  // the one in force (repeats need no letter); null after Z
        Vec3 lastCubic = Vec3::Zero(), lastQuad = Vec3::Zero();  // for S and T
        QChar previous;
        while (!in.atEnd()) {
            const qsizetype at = in.offset();
            if (const QChar c = in.command(); !c.isNull()) {
                command = c;
            } else if (command.isNull()) {
                throw Failure{at, previous.isNull() ? tr("path data must start with M or m, got \"%1\"").arg(d.mid(at, 1))
                                                    : tr("expected a command letter after Z, got \"%1\"").arg(d.mid(at, 1))};
            } else if (!in.atNumber()) {
                throw Failure{at, tr("expected a command letter or a number, got \"%1\"").arg(d.mid(at, 1))};
            }
            const QChar letter = command;
            if (previous.isNull() && letter.toUpper() != QLatin1Char('M'))
                throw Failure{at, tr("path data must start with M or m, got \"%1\"").arg(letter)};
            const bool relative = letter.isLower();
            const Vec3 origin = relative ? out.at() : Vec3::Zero();
            const auto point = [&] {
                const double x = in.number();
                const double y = in.number();
                return Vec3(origin.x() + x, origin.y() + y, 0.0);
            };
            const QChar upper = letter.toUpper();
            const bool cubicBefore = previous == QLatin1Char('C') || previous == QLatin1Char('S');
            const bool quadBefore = previous == QLatin1Char('Q') || previous == QLatin1Char('T');
            switch (upper.toLatin1()) {
            case 'M':
                out.moveTo(point());
                command = relative ? QLatin1Char('l') : QLatin1Char('L');  // further pairs are lines
                break;
            case 'L': out.lineTo(point()); break;
            case 'H': out.lineTo(Vec3(origin.x() + in.number(), out.at().y(), 0.0)); break;
            case 'V': out.lineTo(Vec3(out.at().x(), origin.y() + in.number(), 0.0)); break;
            case 'C': {
                const Vec3 c1 = point(), c2 = point(), p = point();
                out.cubicTo(c1, c2, p);
                lastCubic = c2;
                break;
            }
            case 'S': {
                const Vec3 c1 = cubicBefore ? Vec3(2.0 * out.at() - lastCubic) : out.at();
                const Vec3 c2 = point(), p = point();
                out.cubicTo(c1, c2, p);
                lastCubic = c2;
                break;
            }
            case 'Q': {
                const Vec3 q = point(), p = point();
                out.quadTo(q, p);
                lastQuad = q;
                break;
            }
            case 'T': {
                const Vec3 q = quadBefore ? Vec3(2.0 * out.at() - lastQuad) : out.at();
                out.quadTo(q, point());
                lastQuad = q;
                break;
            }
            case 'A': {
                const double rx = in.number(), ry = in.number(), rotation = in.number();
                const bool large = in.flag(), sweep = in.flag();
                out.arcTo(rx, ry, rotation, large, sweep, point());
                break;
            }
            case 'Z':
                out.close();
                command = QChar();  // numbers after Z need a command first
                break;
            }
            previous = upper;
        }
        return out.take();
    } catch (const Failure& f) {
        return PathDataError{f.offset, f.message, out.take()};
    }
}

std::variant<std::vector<double>, PathDataError> parseNumberList(const QString& text)
{
    Tokens in(text);
    std::vector<double> numbers;
    try {
        while (!in.atEnd()) {
            if (!in.atNumber())
                throw Failure{in.offset(), tr("expected a number, got \"%1\"").arg(text.mid(in.offset(), 1))};
            numbers.push_back(in.number());
        }
    } catch (const Failure& f) {
        return PathDataError{f.offset, f.message, {}};
    }
    return numbers;
}

}  // namespace curves::io
