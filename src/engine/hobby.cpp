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

// Hobby's velocity from the sines and cosines of θ and φ (each segment needs them for its
// handles' directions too).
double hobbyVelocityOf(double st, double ct, double sf, double cf, double tension) noexcept
{
    constexpr double maximum = 4.0;
    static const double sqrt5 = std::sqrt(5.0);
    const double num = 2.0 + std::numbers::sqrt2 * (st - sf / 16.0) * (sf - st / 16.0) * (ct - cf);
    const double denom = 3.0 * tension * (1.0 + 0.5 * (sqrt5 - 1.0) * ct + 0.5 * (3.0 - sqrt5) * cf);
    return denom <= 0.0 || num >= maximum * denom ? maximum : num / denom;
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
    for (std::size_t k = 0; k < segments; ++k) {
        const Vec3 d = spec.points[g.next(k)] - spec.points[k];
        g.chord[k] = std::hypot(d.x(), d.y());
    }
    for (std::size_t k = 0; k < g.n; ++k)
        if (g.closed || (k > 0 && k + 1 < g.n)) {  // the turn from the chord before to the chord after
            const Vec3 a = spec.points[k] - spec.points[g.previous(k)], b = spec.points[g.next(k)] - spec.points[k];
            g.psi[k] = std::atan2(a.x() * b.y() - a.y() * b.x(), a.x() * b.x() + a.y() * b.y());
        }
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
    return hobbyVelocityOf(std::sin(theta), std::cos(theta), std::sin(phi), std::cos(phi), tension);
}

namespace {

// θ_k of every point (empty when a value overflows), and the rows if asked for.
std::vector<double> anglesOf(const CurveSpec& spec, const Geometry& g, std::vector<HobbyRow>* keptRows)
{
    const std::size_t n = g.n;
    // one segment between two curls: both rows say θ_0 + θ_1 = 0 at a curl of 1 (any symmetric
    // arc), so, as MetaPost does, the segment is straight
    const bool straight = !g.closed && n == 2 && !givenAt(spec, 0) && !givenAt(spec, 1);
    const auto row = [&](std::size_t k) {
        HobbyRow r = rowAt(spec, g, k);
        if (straight)
            r = {r.condition, 0.0, 1.0, 0.0, 0.0};
        if (keptRows)
            keptRows->push_back(r);
        return TridiagonalRow{r.sub, r.diag, r.sup, Vec3(r.rhs, 0.0, 0.0)};
    };
    VectorWorkspace work(n);
    std::vector<double> theta(n);
    if (g.closed) {
        const double f = solveCyclicTridiagonalIn(n, row, work).x();
        for (std::size_t k = 0; k < n; ++k)
            theta[k] = work.x(k).x() - work.z(k) * f;
    } else {
        solveTridiagonalIn(n, row, work);
        for (std::size_t k = 0; k < n; ++k)
            theta[k] = work.x(k).x();
    }
    if (!std::all_of(theta.begin(), theta.end(), [](double t) { return std::isfinite(t); }))
        return {};
    return theta;
}

// φ_k of every point from the θ (0 where no segment arrives).
double phiAt(const CurveSpec& spec, const Geometry& g, const std::vector<double>& theta, std::size_t k)
{
    if (!(g.closed || k > 0))
        return 0.0;
    return givenAt(spec, k) ? givenPhi(spec, g, k) : -g.psi[k] - theta[k];
}

}  // namespace

HobbySolution solveHobby(const CurveSpec& spec)
{
    const Geometry g = geometryOf(spec);
    HobbySolution s;
    s.rows.reserve(g.n);
    s.theta = anglesOf(spec, g, &s.rows);
    if (s.theta.empty())
        return {};
    s.phi.resize(g.n);
    for (std::size_t k = 0; k < g.n; ++k)
        s.phi[k] = phiAt(spec, g, s.theta, k);
    s.chord = g.chord;
    s.psi = g.psi;
    return s;
}

std::vector<CubicBezier> hobbySegments(const CurveSpec& spec, std::vector<CubicBezier> storage)
{
    const Geometry g = geometryOf(spec);
    const std::vector<double> theta = anglesOf(spec, g, nullptr);
    storage.clear();
    if (theta.empty())
        return storage;
    const std::size_t segments = g.segments();
    storage.resize(segments);
    for (std::size_t k = 0; k < segments; ++k) {
        const std::size_t next = g.next(k);
        const Vec3& a = spec.points[k];
        const Vec3& b = spec.points[next];
        const Vec3 d = b - a;
        const double t = theta[k], f = phiAt(spec, g, theta, next);
        const double st = std::sin(t), ct = std::cos(t), sf = std::sin(f), cf = std::cos(f);
        const double out = hobbyVelocityOf(st, ct, sf, cf, hobbyTension(spec, k));
        const double in = hobbyVelocityOf(sf, cf, st, ct, hobbyTension(spec, next));
        const Vec3 leaving(ct * d.x() - st * d.y(), st * d.x() + ct * d.y(), 0.0);   // d turned by θ
        const Vec3 arriving(cf * d.x() + sf * d.y(), -sf * d.x() + cf * d.y(), 0.0);  // d turned by -φ
        storage[k] = {a, a + out * leaving, b - in * arriving, b};
    }
    if (!std::all_of(storage.begin(), storage.end(), [](const CubicBezier& z) { return z.allFinite(); }))
        storage.clear();
    return storage;
}

}  // namespace curves::engine
