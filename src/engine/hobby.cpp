#include "engine/hobby.h"

#include "engine/tridiagonal.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace curves::engine {

namespace {

double angleOf(const Vec3& v)
{
    return std::atan2(v.y(), v.x());
}

// An angle brought into (-π, π].
double wrapped(double a)
{
    constexpr double pi = std::numbers::pi;
    a = std::remainder(a, 2.0 * pi);
    return a <= -pi ? a + 2.0 * pi : a;
}

// The bends at the ends of one segment as linear forms in its θ (start) and φ (end).
struct Bends {
    double startTheta, startPhi;  // κ⁺ = startTheta θ + startPhi φ
    double endTheta, endPhi;      // κ⁻ = endTheta θ + endPhi φ
};

Bends bendsOf(double chord, double tensionStart, double tensionEnd)
{
    const double s = tensionStart * tensionStart / chord, e = tensionEnd * tensionEnd / chord;
    return {s * (1.0 / tensionEnd - 3.0), s / tensionEnd, e / tensionStart, e * (1.0 / tensionStart - 3.0)};
}

// A row under construction: coefficients of θ_{k-1}, θ_k, θ_{k+1} and a constant, with every
// φ_j written as -ψ_j - θ_j.
struct RowSum {
    double sub = 0.0, diag = 0.0, sup = 0.0, constant = 0.0;
    void addPhi(double c, double psi, double RowSum::*theta)
    {
        this->*theta -= c;
        constant -= c * psi;
    }
    void addKnownPhi(double c, double phi) { constant += c * phi; }
    [[nodiscard]] HobbyRow row(HobbyRow::Condition condition, double sign) const
    {
        return {condition, sign * sub, sign * diag, sign * sup, -sign * constant};
    }
};

struct Geometry {
    std::size_t n = 0;  // points
    bool closed = false;
    std::vector<double> chord, psi;
    [[nodiscard]] std::size_t segments() const { return closed ? n : n - 1; }
    [[nodiscard]] std::size_t next(std::size_t k) const { return k + 1 == n ? 0 : k + 1; }
    [[nodiscard]] std::size_t previous(std::size_t k) const { return k == 0 ? n - 1 : k - 1; }
};

Geometry geometryOf(const CurveSpec& spec)
{
    Geometry g;
    g.n = spec.points.size();
    g.closed = spec.closed;
    const std::size_t segments = g.segments();
    g.chord.resize(segments);
    g.psi.assign(g.n, 0.0);
    std::vector<double> heading(segments);
    for (std::size_t k = 0; k < segments; ++k) {
        const Vec3 d = spec.points[g.next(k)] - spec.points[k];
        g.chord[k] = std::hypot(d.x(), d.y());
        heading[k] = angleOf(d);
    }
    for (std::size_t k = 0; k < g.n; ++k)
        if (g.closed || (k > 0 && k + 1 < g.n))
            g.psi[k] = wrapped(heading[k] - heading[g.previous(k)]);
    return g;
}

bool givenAt(const CurveSpec& spec, std::size_t k)
{
    return k < spec.tangents.size() && (spec.tangents[k].x() != 0.0 || spec.tangents[k].y() != 0.0);
}

// φ_k at a point with a given direction, from the chord arriving there: taken as -ψ_k - θ_k it
// could be 2π off, and the rows are linear in it.
double givenPhi(const CurveSpec& spec, const Geometry& g, std::size_t k)
{
    const std::size_t before = g.previous(k);
    return wrapped(angleOf(spec.points[k] - spec.points[before]) - angleOf(spec.tangents[k]));
}

HobbyRow rowAt(const CurveSpec& spec, const Geometry& g, std::size_t k)
{
    using Condition = HobbyRow::Condition;
    const std::size_t segments = g.segments();
    if (givenAt(spec, k)) {
        // θ_k from the direction; at an open end θ_n = -φ_n (ψ_n = 0), φ_n from chord n - 1
        const double direction = angleOf(spec.tangents[k]);
        const bool last = !g.closed && k + 1 == g.n;
        const std::size_t chordIndex = last ? k - 1 : k;
        const Vec3 d = spec.points[g.next(chordIndex)] - spec.points[chordIndex];
        return {Condition::GivenDirection, 0.0, 1.0, 0.0, wrapped(direction - angleOf(d))};
    }
    RowSum sum;
    const double tension = hobbyTension(spec, k);
    const bool hasBefore = g.closed || k > 0, hasAfter = g.closed || k + 1 < g.n;
    // ψ of the point a segment arrives at (0 at an open end)
    if (hasBefore && hasAfter) {  // κ⁻_k - κ⁺_k = 0
        const std::size_t before = g.previous(k), after = g.next(k);
        const Bends in = bendsOf(g.chord[before], hobbyTension(spec, before), tension);
        const Bends out = bendsOf(g.chord[k], tension, hobbyTension(spec, after));
        sum.sub += in.endTheta;
        sum.addPhi(in.endPhi, g.psi[k], &RowSum::diag);
        sum.diag -= out.startTheta;
        if (givenAt(spec, after))
            sum.addKnownPhi(-out.startPhi, givenPhi(spec, g, after));
        else
            sum.addPhi(-out.startPhi, g.psi[after], &RowSum::sup);
        return sum.row(Condition::Interior, 1.0);
    }
    if (hasAfter) {  // open start: κ⁺_0 - γ κ⁻_1 = 0, signed for a positive diagonal
        const double curl = spec.start.curl;
        const Bends out = bendsOf(g.chord[0], tension, hobbyTension(spec, 1));
        sum.diag += out.startTheta - curl * out.endTheta;
        if (givenAt(spec, 1))
            sum.addKnownPhi(out.startPhi - curl * out.endPhi, givenPhi(spec, g, 1));
        else
            sum.addPhi(out.startPhi - curl * out.endPhi, g.psi[1], &RowSum::sup);
        return sum.row(Condition::StartCurl, -1.0);
    }
    // open end: κ⁻_n - γ κ⁺_{n-1} = 0 with φ_n = -θ_n
    const double curl = spec.end.curl;
    const std::size_t last = segments - 1;
    const Bends in = bendsOf(g.chord[last], hobbyTension(spec, last), tension);
    sum.sub += in.endTheta - curl * in.startTheta;
    sum.addPhi(in.endPhi - curl * in.startPhi, 0.0, &RowSum::diag);
    return sum.row(Condition::EndCurl, 1.0);
}

}  // namespace

double hobbyTension(const CurveSpec& spec, std::size_t k) noexcept
{
    return k < spec.tensions.size() ? spec.tensions[k] : defaultHobbyTension;
}

double hobbyVelocity(double theta, double phi, double tension) noexcept
{
    constexpr double maximum = 4.0;
    const double st = std::sin(theta), ct = std::cos(theta), sf = std::sin(phi), cf = std::cos(phi);
    const double num = 2.0 + std::numbers::sqrt2 * (st - sf / 16.0) * (sf - st / 16.0) * (ct - cf);
    const double sqrt5 = std::sqrt(5.0);
    const double denom = 3.0 * tension * (1.0 + 0.5 * (sqrt5 - 1.0) * ct + 0.5 * (3.0 - sqrt5) * cf);
    return denom <= 0.0 || num >= maximum * denom ? maximum : num / denom;
}

HobbySolution solveHobby(const CurveSpec& spec)
{
    const Geometry g = geometryOf(spec);
    HobbySolution s;
    const std::size_t n = g.n;
    s.rows.reserve(n);
    for (std::size_t k = 0; k < n; ++k)
        s.rows.push_back(rowAt(spec, g, k));
    // one segment between two curls: both rows say θ_0 + θ_1 = 0 at a curl of 1 (any symmetric
    // arc), so, as MetaPost does, the segment is straight
    if (!g.closed && n == 2 && !givenAt(spec, 0) && !givenAt(spec, 1))
        for (HobbyRow& r : s.rows)
            r = {r.condition, 0.0, 1.0, 0.0, 0.0};
    VectorWorkspace work(n);
    const auto row = [&](std::size_t k) {
        const HobbyRow& r = s.rows[k];
        return TridiagonalRow{r.sub, r.diag, r.sup, Vec3(r.rhs, 0.0, 0.0)};
    };
    s.theta.resize(n);
    if (g.closed) {
        const Vec3 f = solveCyclicTridiagonalIn(n, row, work);
        for (std::size_t k = 0; k < n; ++k)
            s.theta[k] = work.x(k).x() - work.z(k) * f.x();
    } else {
        solveTridiagonalIn(n, row, work);
        for (std::size_t k = 0; k < n; ++k)
            s.theta[k] = work.x(k).x();
    }
    if (!std::all_of(s.theta.begin(), s.theta.end(), [](double t) { return std::isfinite(t); }))
        return {};
    s.phi.resize(n);
    for (std::size_t k = 0; k < n; ++k)
        s.phi[k] = !(g.closed || k > 0) ? 0.0 : givenAt(spec, k) ? givenPhi(spec, g, k) : -g.psi[k] - s.theta[k];
    s.chord = g.chord;
    s.psi = g.psi;
    return s;
}

std::vector<CubicBezier> hobbySegments(const CurveSpec& spec, std::vector<CubicBezier> storage)
{
    const HobbySolution s = solveHobby(spec);
    storage.clear();
    if (s.theta.empty())
        return storage;
    const std::size_t n = spec.points.size(), segments = spec.closed ? n : n - 1;
    storage.resize(segments);
    for (std::size_t k = 0; k < segments; ++k) {
        const std::size_t next = k + 1 == n ? 0 : k + 1;
        const Vec3& a = spec.points[k];
        const Vec3& b = spec.points[next];
        const Vec3 d = b - a;
        const double theta = s.theta[k], phi = s.phi[next];
        const auto rotated = [&d](double angle) {
            const double c = std::cos(angle), sn = std::sin(angle);
            return Vec3(c * d.x() - sn * d.y(), sn * d.x() + c * d.y(), 0.0);
        };
        const double out = hobbyVelocity(theta, phi, hobbyTension(spec, k));
        const double in = hobbyVelocity(phi, theta, hobbyTension(spec, next));
        storage[k] = {a, a + out * rotated(theta), b - in * rotated(-phi), b};
    }
    if (!std::all_of(storage.begin(), storage.end(), [](const CubicBezier& z) { return z.allFinite(); }))
        storage.clear();
    return storage;
}

}  // namespace curves::engine
