#pragma once
// A solved curve: build once from a validated spec, query many times (const). Every kind is
// held as cubic Bézier pieces, the one geometry that painting and every exporter draw:
//  - exact for all kinds but the polynomial above degree 3, which is approximated piecewise
//    within approximationTolerance of the curve's size and flagged (isExact() == false);
//  - point()/derivative() are always exact: the polynomial kind evaluates its barycentric form,
//    graph kinds give x = x_i + t (x_{i+1} - x_i) exactly (docs/engine.md, "Segments").
// No value here is ever NaN or infinite: build() refuses a spec whose solution overflows.

#include "engine/bezier.h"
#include "engine/global_window.h"
#include "engine/local_spline.h"
#include "engine/polynomial.h"
#include "engine/spec_error.h"

#include <optional>
#include <span>
#include <utility>
#include <string>
#include <variant>
#include <vector>

namespace curves::engine {

class PiecewiseCurve;
using BuildResult = std::variant<PiecewiseCurve, SpecError>;
struct Rebuilt;

class PiecewiseCurve {
public:
    PiecewiseCurve() = default;  // an empty curve: no segments

    // Validates, solves (O(n) for every kind but the O(n²) polynomial) and converts to Bézier.
    [[nodiscard]] static BuildResult build(const CurveSpec& spec);

    // After points (or tangents) [firstPoint, lastPoint] of a spec changed, and nothing else:
    // recomputes only the segments those points shape, reusing `previous`, and says which those
    // were: segmentsShapedBy() for local kinds; for natural and function splines the window
    // global_window.h bounds, exact to windowRelativeTolerance of the curve's extent (the whole
    // curve when the window would cover it). The polynomial, and a previous curve that does not
    // match the spec, are built again from scratch (then every segment counts as re-solved).
    [[nodiscard]] static Rebuilt rebuild(PiecewiseCurve previous, const CurveSpec& spec, int firstPoint, int lastPoint);

    // Before a drag of a natural or function spline: the same curve (bit for bit) that also keeps
    // its tangents, so that every rebuild() of the drag is windowed (a full solve, once). Other
    // curves, and one that keeps them already, are returned as they are.
    [[nodiscard]] static PiecewiseCurve preparedForEdits(PiecewiseCurve curve, const CurveSpec& spec);

    [[nodiscard]] CurveKind kind() const noexcept { return m_kind; }
    [[nodiscard]] int dimension() const noexcept { return m_dimension; }
    [[nodiscard]] bool closed() const noexcept { return m_closed; }
    [[nodiscard]] int segmentCount() const noexcept { return m_segmentCount; }
    [[nodiscard]] bool isExact() const noexcept { return m_pieceStart.empty(); }
    // Largest distance of the drawn pieces from the exact curve (0 when exact).
    [[nodiscard]] double approximationError() const noexcept { return m_approximationError; }
    // The tolerance the polynomial approximation is built to, relative to the curve's extent
    // (the diagonal of its x range and sampled y range).
    static constexpr double approximationTolerance = 1e-7;
    // A polynomial whose Lebesgue constant (rounding amplification) exceeds this is refused: its
    // values would not be meaningful in double precision (38 equispaced points pass, 39 do not).
    static constexpr double maxPolynomialConditioning = 1e9;

    // Exact evaluation at (segment, t), t in [0, 1]; out-of-range arguments are clamped.
    // Inline for parametric kinds (a few nanoseconds: it is the sampling hot path).
    [[nodiscard]] CURVES_ALWAYS_INLINE Vec3 point(int segment, double t) const
    {
        if (!isGraphKind(m_kind) && segment >= 0 && segment < m_segmentCount) [[likely]]
            return m_bezier[static_cast<std::size_t>(segment)].point(t < 0.0 ? 0.0 : t > 1.0 ? 1.0 : t);
        return graphOrClampedPoint(segment, t);
    }
    [[nodiscard]] Vec3 derivative(int segment, double t) const;        // dP/dt
    [[nodiscard]] Vec3 secondDerivative(int segment, double t) const;  // d²P/dt²
    [[nodiscard]] Vec3 thirdDerivative(int segment, double t) const;   // d³P/dt³

    // Calls visit(segment, t, point) for `perSegment` (at least 2) parameters
    // t = k / (perSegment - 1) of every segment in order, ends included, with the values point()
    // gives. Each segment is expanded once, so this is the fast way to sample a curve.
    template <typename Visit>
    void forEachSample(int perSegment, Visit&& visit) const;

    // The drawing geometry in curve order: one piece per segment when exact.
    [[nodiscard]] const std::vector<CubicBezier>& bezier() const noexcept { return m_bezier; }
    // The pieces taken out of a curve that is done with (an export keeps no second copy).
    [[nodiscard]] std::vector<CubicBezier> releaseBezier() && noexcept { return std::move(m_bezier); }
    // The pieces that draw one segment.
    [[nodiscard]] std::span<const CubicBezier> segmentPieces(int segment) const;

    // Advice for the user that is not an error ("a degree-9 polynomial oscillates ...").
    [[nodiscard]] const std::vector<std::string>& warnings() const noexcept { return m_warnings; }

private:
    // build() into `storage`, reusing its capacity (a drag re-solves without allocating); a global
    // kind keeps its tangents for windowed rebuilds if asked.
    [[nodiscard]] static BuildResult assemble(const CurveSpec& spec, std::vector<CubicBezier> storage, bool keepTangents = false);
    [[nodiscard]] std::optional<SpecError> buildPolynomial(const CurveSpec& spec);
    [[nodiscard]] int clampSegment(int segment) const noexcept;
    [[nodiscard]] Vec3 graphOrClampedPoint(int segment, double t) const;
    // The segment index and t, clamped into range; nothing for an empty curve.
    [[nodiscard]] std::optional<std::pair<std::size_t, double>> locate(int segment, double t) const noexcept;

    CurveKind m_kind = CurveKind::Natural;
    int m_dimension = 2;
    bool m_closed = false;
    int m_segmentCount = 0;
    std::vector<CubicBezier> m_bezier;
    std::vector<int> m_pieceStart;  // polynomial above degree 3: first piece of each segment, + end
    BarycentricPolynomial m_polynomial;  // polynomial kind only
    std::vector<double> m_knotX;         // polynomial kind: the nodes x_i
    double m_approximationError = 0.0;
    std::vector<std::string> m_warnings;
    GlobalWindowState m_window;  // natural and function kinds being edited
};

// What rebuild() gives: the curve (or why there is none) and the segments it recomputed,
// [first, first + count) wrapping on closed curves; every segment when the whole curve was solved.
struct Rebuilt {
    BuildResult curve;
    SegmentRange resolved;
};

template <typename Visit>
void PiecewiseCurve::forEachSample(int perSegment, Visit&& visit) const
{
    const int n = perSegment < 2 ? 2 : perSegment;
    std::vector<double> ts(static_cast<std::size_t>(n));
    int split = 0;  // samples [0, split) use the expansion about p0, as point() does for t <= 0.5
    for (int k = 0; k < n; ++k) {
        ts[static_cast<std::size_t>(k)] = double(k) / double(n - 1);
        split += ts[static_cast<std::size_t>(k)] <= 0.5 ? 1 : 0;
    }
    for (int s = 0; s < m_segmentCount; ++s) {
        if (isGraphKind(m_kind)) {
            for (int k = 0; k < n; ++k)
                visit(s, ts[static_cast<std::size_t>(k)], point(s, ts[static_cast<std::size_t>(k)]));
            continue;
        }
        const CubicBezier& z = m_bezier[static_cast<std::size_t>(s)];
        const CubicCoefficients head = powerBasis(z), tail = powerBasis(z.reversed());
        for (int k = 0; k < split; ++k)
            visit(s, ts[static_cast<std::size_t>(k)], head.at(ts[static_cast<std::size_t>(k)]));
        for (int k = split; k < n; ++k)
            visit(s, ts[static_cast<std::size_t>(k)], tail.at(1.0 - ts[static_cast<std::size_t>(k)]));
    }
}

}  // namespace curves::engine
