// The O(n) solvers agree with Eigen's dense LU on random strictly diagonally dominant systems,
// plain and cyclic, to 1e-12 relative; sizes 1..200 (cyclic from 3).

#include "engine/tridiagonal.h"

#include <Eigen/LU>
#include <QTest>

#include <random>

using namespace curves::engine;

namespace {

struct Tridiagonal {
    std::vector<double> sub, diag, sup;
};

Tridiagonal randomSystem(std::mt19937_64& rng, int n)
{
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    Tridiagonal a{std::vector<double>(std::size_t(n)), std::vector<double>(std::size_t(n)), std::vector<double>(std::size_t(n))};
    for (std::size_t i = 0; i < std::size_t(n); ++i) {
        a.sub[i] = u(rng);
        a.sup[i] = u(rng);
        a.diag[i] = (std::abs(a.sub[i]) + std::abs(a.sup[i]) + 0.1 + std::abs(u(rng))) * (u(rng) < 0 ? -1 : 1);
    }
    return a;
}

Eigen::MatrixXd dense(const Tridiagonal& a, bool cyclic)
{
    const Eigen::Index n = Eigen::Index(a.diag.size());
    Eigen::MatrixXd m = Eigen::MatrixXd::Zero(n, n);
    for (Eigen::Index i = 0; i < n; ++i) {
        m(i, i) = a.diag[std::size_t(i)];
        if (i > 0)
            m(i, i - 1) = a.sub[std::size_t(i)];
        if (i + 1 < n)
            m(i, i + 1) = a.sup[std::size_t(i)];
    }
    if (cyclic) {
        m(0, n - 1) = a.sub[0];
        m(n - 1, 0) = a.sup[std::size_t(n - 1)];
    }
    return m;
}

void compare(const Tridiagonal& a, bool cyclic, std::mt19937_64& rng)
{
    const std::size_t n = a.diag.size();
    std::uniform_real_distribution<double> u(-10.0, 10.0);
    std::vector<Vec3> rhs(n);
    Eigen::MatrixXd r(Eigen::Index(n), 3);
    for (std::size_t i = 0; i < n; ++i) {
        rhs[i] = Vec3(u(rng), u(rng), u(rng));
        r.row(Eigen::Index(i)) = rhs[i].transpose();
    }
    auto row = [&](std::size_t i) { return TridiagonalRow{a.sub[i], a.diag[i], a.sup[i], rhs[i]}; };
    const std::vector<Vec3> x = cyclic ? solveCyclicTridiagonal(n, row) : solveTridiagonal(n, row);
    const Eigen::MatrixXd expected = dense(a, cyclic).partialPivLu().solve(r);
    for (std::size_t i = 0; i < n; ++i)
        QVERIFY2((x[i] - expected.row(Eigen::Index(i)).transpose()).norm() <= 1e-12 * (1 + expected.norm()),
                 qPrintable(QString("n = %1, row %2").arg(n).arg(i)));
}

}  // namespace

class TridiagonalSolvers final : public QObject {
    Q_OBJECT
private slots:
    void thomasMatchesDenseLu()
    {
        std::mt19937_64 rng(11);
        for (int n : {1, 2, 3, 4, 7, 50, 200})
            compare(randomSystem(rng, n), false, rng);
    }

    void shermanMorrisonMatchesDenseLuForCyclicSystems()
    {
        std::mt19937_64 rng(12);
        for (int n : {3, 4, 5, 9, 64, 200})
            compare(randomSystem(rng, n), true, rng);
    }
};

QTEST_APPLESS_MAIN(TridiagonalSolvers)
#include "tst_tridiagonal.moc"
