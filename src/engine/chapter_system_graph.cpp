// The systems of the graph kinds: the Vandermonde system (14.1) and the global-x cubic pieces (14.2).

#include "engine/chapter_system_rows.h"

namespace curves::engine::detail {

namespace {

using std::to_string;

std::string pointText(const Vec3& p)
{
    return "(" + displayNumber(p.x()) + ", " + displayNumber(p.y()) + ")";
}

}  // namespace

LinearSystem vandermonde(const CurveSpec& spec)
{
    LinearSystem s;
    s.form = SystemForm::Vandermonde;
    s.title = "Interpolating polynomial (14.1): y = a + b x + c x² + ...";
    s.columns = {"y"};
    const int n = static_cast<int>(spec.points.size());
    for (int k = 0; k < n; ++k)
        s.unknowns.push_back(n <= 8 ? std::string(1, char('a' + k)) : "a" + to_string(k));
    s.matrix.resize(n, n);
    s.rhs.resize(n, 1);
    for (int i = 0; i < n; ++i) {
        const Vec3& p = spec.points[static_cast<std::size_t>(i)];
        double power = 1.0;
        for (int k = 0; k < n; ++k, power *= p.x())
            s.matrix(i, k) = power;
        s.rhs(i, 0) = p.y();
        s.rowLabels.push_back("through " + pointText(p));
    }
    return s;
}

// Row order as in the errata: the interpolation rows segment by segment, then C1 and C2 at each
// interior knot, then the start and end conditions.
LinearSystem globalCubic(const CurveSpec& spec)
{
    LinearSystem s;
    s.form = SystemForm::GlobalCubic;
    s.title = "Cubic pieces in x (14.2): f_i(x) = a_i + b_i x + c_i x² + d_i x³";
    s.columns = {"y"};
    const auto& p = spec.points;
    const int segments = static_cast<int>(p.size()) - 1;
    nameUnknowns(s, segments, "abcd");
    Rows rows(s, 4 * segments);
    auto x = [&](int i) { return p[static_cast<std::size_t>(i)].x(); };
    for (int i = 0; i < segments; ++i)
        for (int end = 0; end < 2; ++end) {
            const double xv = x(i + end), y = p[static_cast<std::size_t>(i + end)].y();
            const int b = 4 * i;
            rows.add("f" + to_string(i) + "(" + displayNumber(xv) + ") = " + displayNumber(y),
                     {{b, 1.0}, {b + 1, xv}, {b + 2, xv * xv}, {b + 3, xv * xv * xv}}, scalarRow(y));
        }
    for (int k = 1; k < segments; ++k) {
        const double xv = x(k);
        const int l = 4 * (k - 1), r = 4 * k;
        rows.add("C1 at x = " + displayNumber(xv),
                 {{l + 1, 1.0}, {l + 2, 2 * xv}, {l + 3, 3 * xv * xv}, {r + 1, -1.0}, {r + 2, -2 * xv},
                  {r + 3, -3 * xv * xv}},
                 scalarRow(0.0));
        rows.add("C2 at x = " + displayNumber(xv), {{l + 2, 2.0}, {l + 3, 6 * xv}, {r + 2, -2.0}, {r + 3, -6 * xv}},
                 scalarRow(0.0));
    }
    auto endRow = [&](const EndCondition& e, int segment, double xv) {
        const int b = 4 * segment;
        if (e.type == EndCondition::Type::Clamped)
            rows.add("slope at x = " + displayNumber(xv), {{b + 1, 1.0}, {b + 2, 2 * xv}, {b + 3, 3 * xv * xv}},
                     scalarRow(e.slope));
        else
            rows.add("f" + to_string(segment) + "''(" + displayNumber(xv) + ") = 0", {{b + 2, 2.0}, {b + 3, 6 * xv}},
                     scalarRow(0.0));
    };
    endRow(spec.start, 0, x(0));
    endRow(spec.end, segments - 1, x(segments));
    rows.finish();
    return s;
}

}  // namespace curves::engine::detail
