// Hobby's system for the angles θ_k (engine/hobby.h): one row a point, labelled by what it says.
// Not the chapter's, but shown the same way, beside the chapter's kinds.

#include "engine/chapter_system_rows.h"
#include "engine/hobby.h"

#include <cstdio>

namespace curves::engine::detail {

namespace {

std::string number(double v)
{
    char text[32];
    std::snprintf(text, sizeof text, "%g", v);
    return text;
}

std::string labelOf(const HobbyRow& row, const CurveSpec& spec, std::size_t k)
{
    const std::string point = "p" + std::to_string(k);
    switch (row.condition) {
    case HobbyRow::Condition::Interior: return "mock curvature at " + point;
    case HobbyRow::Condition::StartCurl: return "curl " + number(spec.start.curl) + " at " + point;
    case HobbyRow::Condition::EndCurl: return "curl " + number(spec.end.curl) + " at " + point;
    case HobbyRow::Condition::GivenDirection: return "direction at " + point;
    }
    return point;
}

}  // namespace

LinearSystem hobbyAngles(const CurveSpec& spec)
{
    LinearSystem s;
    s.form = SystemForm::HobbyAngles;
    s.title = "Hobby's angles: θ_k from chord k to the direction leaving p_k, with φ_k = −ψ_k − θ_k (ψ_k the chords' turn)";
    s.columns = {"rad"};
    const HobbySolution solution = solveHobby(spec);
    const int n = int(solution.rows.size());
    for (int k = 0; k < n; ++k)
        s.unknowns.push_back("θ" + std::to_string(k));
    Rows rows(s, n);
    for (int k = 0; k < n; ++k) {
        const HobbyRow& r = solution.rows[std::size_t(k)];
        // the neighbours wrap on a closed curve; at an open end their coefficients are 0
        const int before = k == 0 ? n - 1 : k - 1, after = k + 1 == n ? 0 : k + 1;
        rows.add(labelOf(r, spec, std::size_t(k)), {{before, r.sub}, {k, r.diag}, {after, r.sup}}, scalarRow(r.rhs));
    }
    rows.finish();
    return s;
}

}  // namespace curves::engine::detail
