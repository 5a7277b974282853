#include "engine/validate.h"

#include "engine/hobby.h"

#include <algorithm>
#include <cmath>
#include <string>

namespace curves::engine {

namespace {

using std::to_string;

std::string pointField(int i)
{
    return "points[" + to_string(i) + "]";
}

SpecError pointError(int i, std::string message)
{
    return SpecError{pointField(i), i, std::move(message)};
}

bool isFinite(const Vec3& v)
{
    return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}

// "y is not a finite number (nan)" for the first bad component.
std::string nonFiniteMessage(const Vec3& v)
{
    static constexpr const char* axes[] = {"x", "y", "z"};
    for (int a = 0; a < 3; ++a)
        if (!std::isfinite(v[a]))
            return std::string(axes[a]) + " is not a finite number (" + formatNumber(v[a]) + ")";
    return {};
}

std::string countText(int count, const char* what)
{
    return to_string(count) + " " + what + (count == 1 ? "" : "s");
}

std::string article(CurveKind kind, bool closed)
{
    return std::string(closed ? "a closed " : "an open ") + std::string(kindTitle(kind));
}

// "a function spline", "an interpolating polynomial"
std::string withArticle(CurveKind kind)
{
    const std::string title(kindTitle(kind));
    return (std::string("aeiou").find(title.front()) != std::string::npos ? "an " : "a ") + title;
}

std::optional<SpecError> checkPointCount(const CurveSpec& spec)
{
    const int n = static_cast<int>(spec.points.size());
    const int least = minimumPoints(spec.kind, spec.closed);
    if (spec.kind == CurveKind::Bezier) {
        const bool fits = spec.closed ? n % 3 == 0 : n % 3 == 1;
        if (n < least || !fits) {
            const std::string rule = spec.closed ? "3k points (3, 6, 9, ...)" : "3k+1 points (4, 7, 10, ...)";
            return SpecError{"points", -1,
                             article(spec.kind, spec.closed) + " needs " + rule +
                                 ": anchor, control, control, anchor, ...; got " + to_string(n)};
        }
        return std::nullopt;
    }
    if (n < least)
        return SpecError{"points", -1,
                         article(spec.kind, spec.closed) + " needs at least " +
                             countText(least, "point") + ", got " + to_string(n)};
    if (spec.kind == CurveKind::Polynomial && n > maxPolynomialPoints)
        return SpecError{"points", -1,
                         "a single interpolating polynomial is limited to " +
                             countText(maxPolynomialPoints, "point") + " (degree " +
                             to_string(maxPolynomialPoints - 1) + "), got " + to_string(n) +
                             "; use a function spline for more"};
    return std::nullopt;
}

bool pointIsValid(const Vec3& p, int dimension)
{
    return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.z()) && (dimension == 3 || p.z() == 0.0);
}

// What each chord must satisfy: graphs need increasing x, chordal and centripetal knots a
// non-zero length; |b - a| > 0 exactly when its square is (knots take the root of the same sum).
enum class ChordRule { Any, IncreasingX, NonZero };

ChordRule chordRule(const CurveSpec& spec)
{
    if (isGraphKind(spec.kind))
        return ChordRule::IncreasingX;
    if (spec.kind == CurveKind::Hobby || (usesParameterization(spec.kind) && spec.parameterization != Parameterization::Uniform))
        return ChordRule::NonZero;
    return ChordRule::Any;
}

bool chordIsValid(const Vec3& a, const Vec3& b, ChordRule rule)
{
    switch (rule) {
    case ChordRule::IncreasingX: return b.x() > a.x();
    case ChordRule::NonZero: return (b - a).squaredNorm() > 0.0;
    case ChordRule::Any: return true;
    }
    return true;
}

std::optional<SpecError> checkPoint(const CurveSpec& spec, int i)
{
    const Vec3& p = spec.points[static_cast<std::size_t>(i)];
    if (!isFinite(p))
        return pointError(i, nonFiniteMessage(p));
    if (!pointIsValid(p, spec.dimension))
        return pointError(i, "z must be 0 in a 2-D curve, got " + formatNumber(p.z()));
    return std::nullopt;
}

// The chord from point i to its successor (wrapping when closed).
std::optional<SpecError> checkChord(const CurveSpec& spec, int i)
{
    const int n = static_cast<int>(spec.points.size());
    const int j = i + 1 < n ? i + 1 : 0;
    if (j == 0 && !spec.closed)
        return std::nullopt;
    const Vec3& a = spec.points[static_cast<std::size_t>(i)];
    const Vec3& b = spec.points[static_cast<std::size_t>(j)];
    const ChordRule rule = chordRule(spec);
    if (chordIsValid(a, b, rule) || (rule == ChordRule::IncreasingX && j == 0))
        return std::nullopt;
    if (rule == ChordRule::IncreasingX)
        return pointError(j, "x must increase (x[" + to_string(i) + "] = " + formatNumber(a.x()) +
                                 ", x[" + to_string(j) + "] = " + formatNumber(b.x()) + ")");
    if (spec.kind == CurveKind::Hobby) {  // its angles are measured along the chords
        if (j == 0)
            return pointError(i, "the last point coincides with the first (points[0]); a closed curve "
                                 "joins them itself, so remove the duplicate");
        return pointError(j, pointField(i) + " and " + pointField(j) + " coincide: a Hobby spline needs "
                                 "a non-zero distance between neighbours (move one)");
    }
    const std::string param(parameterizationName(spec.parameterization));
    if (j == 0)
        return pointError(i, "the last point coincides with the first (points[0]); a closed curve "
                             "joins them itself, so remove the duplicate or use uniform knots");
    return pointError(j, pointField(i) + " and " + pointField(j) + " coincide: a " + param +
                             " parameterization needs a non-zero distance between neighbours "
                             "(move one, or use uniform knots)");
}

std::optional<SpecError> checkEnd(const EndCondition& end, CurveKind kind, int dimension,
                                  const char* field)
{
    if (end.type != EndCondition::Type::Clamped)
        return std::nullopt;
    if (kind == CurveKind::Function) {
        if (!std::isfinite(end.slope))
            return SpecError{std::string(field) + ".slope", -1,
                             "the slope dy/dx is not a finite number (" + formatNumber(end.slope) + ")"};
        return std::nullopt;
    }
    if (!isFinite(end.derivative))
        return SpecError{std::string(field) + ".slope", -1, nonFiniteMessage(end.derivative)};
    if (dimension == 2 && end.derivative.z() != 0.0)
        return SpecError{std::string(field) + ".slope", -1, "z must be 0 in a 2-D curve"};
    return std::nullopt;
}

std::optional<SpecError> checkTangents(const CurveSpec& spec)
{
    const std::size_t n = spec.points.size();
    if (spec.tangents.size() != n)
        return SpecError{"tangents", -1,
                         "a Hermite spline needs one tangent per point (" + countText(int(n), "point") +
                             "), got " + to_string(spec.tangents.size())};
    for (std::size_t i = 0; i < n; ++i) {
        const Vec3& m = spec.tangents[i];
        const std::string field = "tangents[" + to_string(i) + "]";
        if (!isFinite(m))
            return SpecError{field, int(i), nonFiniteMessage(m)};
        if (spec.dimension == 2 && m.z() != 0.0)
            return SpecError{field, int(i), "z must be 0 in a 2-D curve, got " + formatNumber(m.z())};
    }
    return std::nullopt;
}

// A Hobby spline's counts (O(1)): tensions and directions are one a point, or none.
std::optional<SpecError> checkHobbyShape(const CurveSpec& spec)
{
    const std::size_t n = spec.points.size();
    if (!spec.tensions.empty() && spec.tensions.size() != n)
        return SpecError{"tensions", -1, "a Hobby spline takes one tension per point (" + countText(int(n), "point") +
                                             ") or none, got " + to_string(spec.tensions.size())};
    if (!spec.tangents.empty() && spec.tangents.size() != n)
        return SpecError{"directions", -1, "a Hobby spline takes one direction per point (" + countText(int(n), "point") +
                                               ", [0, 0] where free) or none, got " + to_string(spec.tangents.size())};
    if (!spec.closed)
        for (const auto& [end, field] : {std::pair{&spec.start, "start.curl"}, std::pair{&spec.end, "end.curl"}})
            if (!(end->curl >= 0.0 && end->curl <= maximumHobbyCurl))
                return SpecError{field, -1, "must be between 0 and " + formatNumber(maximumHobbyCurl) + ", got " + formatNumber(end->curl)};
    return std::nullopt;
}

// Each tension and direction of a Hobby spline (O(n)).
std::optional<SpecError> checkHobbyValues(const CurveSpec& spec)
{
    for (std::size_t i = 0; i < spec.tensions.size(); ++i)
        if (!(spec.tensions[i] >= minimumHobbyTension && spec.tensions[i] <= maximumHobbyTension))
            return SpecError{"tensions[" + to_string(i) + "]", int(i),
                             "must be between " + formatNumber(minimumHobbyTension) + " and " + formatNumber(maximumHobbyTension) +
                                 ", got " + formatNumber(spec.tensions[i])};
    for (std::size_t i = 0; i < spec.tangents.size(); ++i) {
        const Vec3& m = spec.tangents[i];
        const std::string field = "directions[" + to_string(i) + "]";
        if (!isFinite(m))
            return SpecError{field, int(i), nonFiniteMessage(m)};
        if (m.z() != 0.0)
            return SpecError{field, int(i), "z must be 0 in a 2-D curve, got " + formatNumber(m.z())};
    }
    return std::nullopt;
}

std::optional<SpecError> checkShape(const CurveSpec& spec)
{
    if (spec.dimension != 2 && spec.dimension != 3)
        return SpecError{"dimension", -1, "must be 2 or 3, got " + to_string(spec.dimension)};
    if (isGraphKind(spec.kind) && spec.closed)
        return SpecError{"closed", -1, withArticle(spec.kind) + " is a graph y(x) and cannot be closed"};
    if (isGraphKind(spec.kind) && spec.dimension != 2)
        return SpecError{"dimension", -1, withArticle(spec.kind) + " is a graph y(x) in the plane and cannot be 3-D"};
    if (isPlanarKind(spec.kind) && spec.dimension != 2)
        return SpecError{"dimension", -1, withArticle(spec.kind) + " is made in the plane (its angles turn about one axis) and cannot be 3-D"};
    if (spec.kind == CurveKind::Cardinal && !(spec.tension >= -1.0 && spec.tension <= 1.0))
        return SpecError{"tension", -1, "must be between -1 and 1, got " + formatNumber(spec.tension)};
    return std::nullopt;
}

}  // namespace

std::optional<SpecError> validatePoints(const CurveSpec& spec, int first, int last)
{
    const int n = static_cast<int>(spec.points.size());
    if (n == 0 || last < first)
        return std::nullopt;
    auto wrap = [&](int i) { return ((i % n) + n) % n; };
    const int span = std::min(last - first + 1, n);
    for (int k = 0; k < span; ++k)
        if (auto e = checkPoint(spec, wrap(first + k)))
            return e;
    if (spec.kind == CurveKind::Hermite && spec.tangents.size() == spec.points.size())
        for (int k = 0; k < span; ++k) {
            const int i = wrap(first + k);
            const Vec3& m = spec.tangents[static_cast<std::size_t>(i)];
            if (!isFinite(m) || (spec.dimension == 2 && m.z() != 0.0))
                return checkTangents(spec);
        }
    // the chords into and out of the range: chord i joins point i to point i+1
    const int lastChord = spec.closed ? std::min(last, first + n - 2) : last;
    for (int i = first - 1; i <= lastChord; ++i) {
        if (!spec.closed && (i < 0 || i + 1 >= n))
            continue;
        if (auto e = checkChord(spec, wrap(i)))
            return e;
    }
    return std::nullopt;
}

std::optional<SpecError> validateShape(const CurveSpec& spec)
{
    if (auto e = checkShape(spec))
        return e;
    if (auto e = checkPointCount(spec))
        return e;
    if (spec.kind == CurveKind::Hermite && spec.tangents.size() != spec.points.size())
        return checkTangents(spec);
    if (spec.kind == CurveKind::Hobby)
        if (auto e = checkHobbyShape(spec))
            return e;
    if (usesEndConditions(spec.kind) && !spec.closed) {
        if (auto e = checkEnd(spec.start, spec.kind, spec.dimension, "start"))
            return e;
        if (auto e = checkEnd(spec.end, spec.kind, spec.dimension, "end"))
            return e;
    }
    return std::nullopt;
}

std::optional<SpecError> validate(const CurveSpec& spec)
{
    if (auto e = checkShape(spec))
        return e;
    if (auto e = checkPointCount(spec))
        return e;
    // one tight pass with plain predicates; a message is only composed for the first failure
    const std::vector<Vec3>& p = spec.points;
    const std::size_t n = p.size();
    const ChordRule rule = chordRule(spec);
    for (std::size_t i = 0; i < n; ++i) {
        if (!pointIsValid(p[i], spec.dimension))
            return checkPoint(spec, static_cast<int>(i));
        if (i > 0 && !chordIsValid(p[i - 1], p[i], rule))
            return checkChord(spec, static_cast<int>(i - 1));
    }
    if (spec.closed && !chordIsValid(p[n - 1], p[0], rule))
        return checkChord(spec, static_cast<int>(n - 1));
    if (spec.kind == CurveKind::Hermite)
        if (auto e = checkTangents(spec))
            return e;
    if (auto e = validateShape(spec))
        return e;
    if (spec.kind == CurveKind::Hobby)
        return checkHobbyValues(spec);
    return std::nullopt;
}

}  // namespace curves::engine
