#pragma once
// Internal to the chapter_system*.cpp files: a labelled-row builder and the per-form assemblers.

#include "engine/chapter_system.h"
#include "engine/spec_error.h"

#include <initializer_list>
#include <string>
#include <utility>

namespace curves::engine::detail {

// Collects labelled rows, then packs them into the dense matrix.
class Rows {
public:
    Rows(LinearSystem& system, int unknowns) : m_system(system), m_unknowns(unknowns) {}

    // coefficients: (unknown index, value) pairs, summed; rhs: one value per column
    void add(std::string label, std::initializer_list<std::pair<int, double>> coefficients,
             const Eigen::RowVectorXd& rhs);
    void finish();

private:
    LinearSystem& m_system;
    int m_unknowns;
    std::vector<Eigen::RowVectorXd> m_rows, m_rhs;
};

inline Eigen::RowVectorXd scalarRow(double v)
{
    return Eigen::RowVectorXd::Constant(1, v);
}

inline Eigen::RowVectorXd coordinateRow(const Vec3& v, int dimension)
{
    return v.head(dimension).transpose();
}

// Unknowns named letter + segment: "a0", "b0", "c0", "d0", "a1", ...
void nameUnknowns(LinearSystem& s, int segments, const char* letters);

LinearSystem vandermonde(const CurveSpec& spec);
LinearSystem globalCubic(const CurveSpec& spec);
LinearSystem parameterizedCubic(const CurveSpec& spec);
LinearSystem hermiteBasis(const CurveSpec& spec);
LinearSystem hobbyAngles(const CurveSpec& spec);

}  // namespace curves::engine::detail
