// The systems of the parametric kinds: three unknowns a segment (14.3, 14.4) and the Hermite
// basis of each local segment (14.5).

#include "engine/bezier.h"
#include "engine/chapter_system_rows.h"
#include "engine/knots.h"
#include "engine/local_spline.h"

namespace curves::engine::detail {

namespace {

using std::to_string;

std::vector<std::string> axisNames(int dimension)
{
    return dimension == 3 ? std::vector<std::string>{"x", "y", "z"} : std::vector<std::string>{"x", "y"};
}

// Words for the place of knot k: "x = 2" for a function graph, "p2" for a parametric curve.
struct KnotNames {
    const CurveSpec& spec;
    [[nodiscard]] std::string at(int k) const
    {
        const int n = static_cast<int>(spec.points.size());
        if (spec.kind == CurveKind::Function)
            return "x = " + displayNumber(spec.points[static_cast<std::size_t>(k)].x());
        return "p" + to_string(k % n);
    }
    // "(2, 2)" for a graph, "p2" for a parametric curve
    [[nodiscard]] std::string point(int k) const
    {
        const int n = static_cast<int>(spec.points.size());
        const Vec3& p = spec.points[static_cast<std::size_t>(k % n)];
        if (spec.kind == CurveKind::Function)
            return "(" + displayNumber(p.x()) + ", " + displayNumber(p.y()) + ")";
        return "p" + to_string(k % n);
    }
};

}  // namespace

// Unknowns b_i, c_i, d_i (a_i = y_i is known). Rows in the chapter's order: start condition, then
// for each segment its end point, C1 and C2 with the next segment, then the end condition.
// C1: b_i + 2c_i + 3d_i - (h_i / h_{i+1}) b_{i+1} = 0;  C2: 2c_i + 6d_i - 2 (h_i / h_{i+1})² c_{i+1} = 0.
LinearSystem parameterizedCubic(const CurveSpec& spec)
{
    const bool graph = spec.kind == CurveKind::Function;
    LinearSystem s;
    s.form = SystemForm::ParameterizedCubic;
    s.title = graph ? "Parameterized pieces (14.3): f_i(t) = y_i + b_i t + c_i t² + d_i t³"
                    : "Space curve (14.4): P_i(t) = p_i + b_i t + c_i t² + d_i t³";
    s.columns = graph ? std::vector<std::string>{"y"} : axisNames(spec.dimension);
    const auto& p = spec.points;
    const int n = static_cast<int>(p.size());
    std::vector<double> h;
    if (graph)
        for (int i = 0; i + 1 < n; ++i)
            h.push_back(p[static_cast<std::size_t>(i + 1)].x() - p[static_cast<std::size_t>(i)].x());
    else
        h = knotIntervals(p, spec.closed, spec.parameterization);
    const int segments = static_cast<int>(h.size());
    nameUnknowns(s, segments, "bcd");
    Rows rows(s, 3 * segments);
    const KnotNames names{spec};
    // the value carried by a row: y alone for a graph, the coordinates otherwise
    auto value = [&](const Vec3& v) { return graph ? scalarRow(v.y()) : coordinateRow(v, spec.dimension); };
    auto endValue = [&](const EndCondition& e, double hi) {
        return graph ? scalarRow(hi * e.slope) : coordinateRow(hi * e.derivative, spec.dimension);
    };
    const Eigen::RowVectorXd zero = Eigen::RowVectorXd::Zero(static_cast<Eigen::Index>(s.columns.size()));
    if (!spec.closed) {
        if (spec.start.type == EndCondition::Type::Clamped)
            rows.add("slope at " + names.at(0), {{0, 1.0}}, endValue(spec.start, h[0]));
        else
            rows.add("natural start at " + names.at(0), {{1, 2.0}}, zero);
    }
    for (int i = 0; i < segments; ++i) {
        const int next = (i + 1) % n, b = 3 * i;
        const Vec3 delta = p[static_cast<std::size_t>(next)] - p[static_cast<std::size_t>(i)];
        rows.add((graph ? "f" : "P") + to_string(i) + " through " + names.point(i + 1),
                 {{b, 1.0}, {b + 1, 1.0}, {b + 2, 1.0}}, value(delta));
        if (i + 1 == segments && !spec.closed)
            break;
        const int nb = 3 * ((i + 1) % segments);
        const double r = h[static_cast<std::size_t>(i)] / h[static_cast<std::size_t>((i + 1) % segments)];
        rows.add("C1 at " + names.at(i + 1), {{b, 1.0}, {b + 1, 2.0}, {b + 2, 3.0}, {nb, -r}}, zero);
        rows.add("C2 at " + names.at(i + 1), {{b + 1, 2.0}, {b + 2, 6.0}, {nb + 1, -2.0 * r * r}}, zero);
    }
    if (!spec.closed) {
        const int b = 3 * (segments - 1);
        if (spec.end.type == EndCondition::Type::Clamped)
            rows.add("slope at " + names.at(segments), {{b, 1.0}, {b + 1, 2.0}, {b + 2, 3.0}},
                     endValue(spec.end, h.back()));
        else
            rows.add("natural end at " + names.at(segments), {{b + 1, 2.0}, {b + 2, 6.0}}, zero);
    }
    rows.finish();
    return s;
}

// Per segment, the Hermite conditions P(0) = start, P(1) = end, P'(0) = m_start, P'(1) = m_end on
// a + b t + c t² + d t³ (the matrix is the same for every segment; only the right side changes).
LinearSystem hermiteBasis(const CurveSpec& spec)
{
    LinearSystem s;
    s.form = SystemForm::HermiteBasis;
    s.title = "Hermite basis (14.5): P_i(t) = a_i + b_i t + c_i t² + d_i t³ from end points and tangents";
    s.columns = axisNames(spec.dimension);
    const int segments = segmentCountFor(spec);
    const int n = static_cast<int>(spec.points.size());
    const bool namedPoints = isInterpolatingKind(spec.kind);
    const bool uniformTangents = spec.kind == CurveKind::Cardinal ||
                                 (spec.kind == CurveKind::CatmullRom && spec.parameterization == Parameterization::Uniform);
    nameUnknowns(s, segments, "abcd");
    Rows rows(s, 4 * segments);
    for (int i = 0; i < segments; ++i) {
        const CubicBezier z = localSegment(spec, i);
        Vec3 m0 = 3.0 * (z.c1 - z.p0), m1 = 3.0 * (z.p3 - z.c2);
        if (spec.kind == CurveKind::Hermite) {
            m0 = spec.tangents[static_cast<std::size_t>(i)];
            m1 = spec.tangents[static_cast<std::size_t>((i + 1) % n)];
        } else if (uniformTangents) {
            m0 = cardinalTangent(spec, i);
            m1 = cardinalTangent(spec, i + 1);
        }
        const std::string P = "P" + to_string(i);
        const std::string a = namedPoints ? " = p" + to_string(i) : "";
        const std::string e = namedPoints ? " = p" + to_string((i + 1) % n) : "";
        const std::string ma = namedPoints ? " = m" + to_string(i) : "";
        const std::string me = namedPoints ? " = m" + to_string((i + 1) % n) : "";
        const int b = 4 * i;
        rows.add(P + "(0)" + a, {{b, 1.0}}, coordinateRow(z.p0, spec.dimension));
        rows.add(P + "(1)" + e, {{b, 1.0}, {b + 1, 1.0}, {b + 2, 1.0}, {b + 3, 1.0}}, coordinateRow(z.p3, spec.dimension));
        rows.add(P + "'(0)" + ma, {{b + 1, 1.0}}, coordinateRow(m0, spec.dimension));
        rows.add(P + "'(1)" + me, {{b + 1, 1.0}, {b + 2, 2.0}, {b + 3, 3.0}}, coordinateRow(m1, spec.dimension));
    }
    rows.finish();
    return s;
}

}  // namespace curves::engine::detail
