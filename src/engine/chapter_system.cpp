#include "engine/chapter_system.h"

#include "engine/chapter_system_rows.h"
#include "engine/validate.h"

#include <Eigen/LU>

#include <algorithm>

namespace curves::engine {

namespace detail {

void Rows::add(std::string label, std::initializer_list<std::pair<int, double>> coefficients,
               const Eigen::RowVectorXd& rhs)
{
    Eigen::RowVectorXd row = Eigen::RowVectorXd::Zero(m_unknowns);
    for (const auto& [index, value] : coefficients)
        row[index] += value;
    m_rows.push_back(std::move(row));
    m_rhs.push_back(rhs);
    m_system.rowLabels.push_back(std::move(label));
}

void Rows::finish()
{
    const auto n = static_cast<Eigen::Index>(m_rows.size());
    m_system.matrix.resize(n, m_unknowns);
    m_system.rhs.resize(n, static_cast<Eigen::Index>(m_system.columns.size()));
    for (Eigen::Index r = 0; r < n; ++r) {
        m_system.matrix.row(r) = m_rows[static_cast<std::size_t>(r)];
        m_system.rhs.row(r) = m_rhs[static_cast<std::size_t>(r)];
    }
}

void nameUnknowns(LinearSystem& s, int segments, const char* letters)
{
    for (int i = 0; i < segments; ++i)
        for (const char* c = letters; *c; ++c)
            s.unknowns.push_back(std::string(1, *c) + std::to_string(i));
}

}  // namespace detail

std::vector<SystemForm> chapterForms(CurveKind kind)
{
    switch (kind) {
    case CurveKind::Polynomial: return {SystemForm::Vandermonde};
    case CurveKind::Function: return {SystemForm::GlobalCubic, SystemForm::ParameterizedCubic};
    case CurveKind::Natural: return {SystemForm::ParameterizedCubic};
    case CurveKind::Hobby: return {SystemForm::HobbyAngles};
    default: return {SystemForm::HermiteBasis};
    }
}

std::optional<LinearSystem> chapterSystem(const CurveSpec& spec, SystemForm form, int maxSegments)
{
    const std::vector<SystemForm> forms = chapterForms(spec.kind);
    if (std::find(forms.begin(), forms.end(), form) == forms.end() || validate(spec))
        return std::nullopt;
    if (segmentCountFor(spec) > maxSegments)
        return std::nullopt;
    switch (form) {
    case SystemForm::Vandermonde: return detail::vandermonde(spec);
    case SystemForm::GlobalCubic: return detail::globalCubic(spec);
    case SystemForm::ParameterizedCubic: return detail::parameterizedCubic(spec);
    case SystemForm::HermiteBasis: return detail::hermiteBasis(spec);
    case SystemForm::HobbyAngles: return detail::hobbyAngles(spec);
    }
    return std::nullopt;
}

Eigen::MatrixXd solveDense(const LinearSystem& system)
{
    return Eigen::PartialPivLU<Eigen::MatrixXd>(system.matrix).solve(system.rhs);
}

}  // namespace curves::engine
