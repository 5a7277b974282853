// The engine's global splines against an independent implementation: SciPy's CubicSpline with
// natural, clamped and periodic ends, on seeded random point sets of 3..200 points, 2-D and 3-D,
// with uniform, chordal and centripetal knots, and the function kind. The data and its generator
// are in tests/data/golden and tests/data/tools/make_golden.py. Tolerance: 1e-10 of the curve's
// extent (SciPy solves the same banded system by a different route).

#include "support/engine_support.h"
#include "support/reference_lines.h"

#include <QFile>

#include <sstream>

using namespace curves::engine;

namespace {

struct GoldenCase {
    std::string name;
    CurveSpec spec;
    struct Sample { int segment; double t; Vec3 p; };
    std::vector<Sample> samples;
};

Vec3 readVec(std::istringstream& in, int dim)
{
    Vec3 v = Vec3::Zero();
    for (int k = 0; k < dim; ++k)
        in >> v[k];
    return v;
}

std::string value(const std::string& header, const std::string& key)
{
    const auto at = header.find(" " + key + "=");
    const auto begin = at + key.size() + 2;
    return header.substr(begin, header.find(' ', begin) - begin);
}

std::vector<GoldenCase> readGolden(const QString& path)
{
    std::vector<GoldenCase> cases;
    curves::test::forEachReferenceLine(path, [&](const std::string& word, std::istringstream& in, const std::string& line) {
        if (word == "case") {
            GoldenCase c;
            in >> c.name;
            c.spec.kind = *kindFromName(value(line, "kind"));
            c.spec.closed = value(line, "closed") == "1";
            c.spec.parameterization = *parameterizationFromName(value(line, "param"));
            c.spec.dimension = std::stoi(value(line, "dim"));
            cases.push_back(std::move(c));
        } else if (word == "slope") {
            CurveSpec& s = cases.back().spec;
            std::string which;
            in >> which;
            EndCondition& end = which == "start" ? s.start : s.end;
            end.type = EndCondition::Type::Clamped;
            if (s.kind == CurveKind::Function)
                in >> end.slope;
            else
                end.derivative = readVec(in, s.dimension);
        } else if (word == "point") {
            cases.back().spec.points.push_back(readVec(in, cases.back().spec.dimension));
        } else if (word == "sample") {
            GoldenCase::Sample s{};
            in >> s.segment >> s.t;
            s.p = readVec(in, cases.back().spec.dimension);
            cases.back().samples.push_back(s);
        }
    });
    return cases;
}

}  // namespace

class Golden final : public QObject {
    Q_OBJECT
private slots:
    void enginesGlobalSplinesMatchScipy()
    {
        const std::vector<GoldenCase> cases = readGolden(QStringLiteral(CURVES_TEST_DATA "/golden/cubic_splines.txt"));
        QVERIFY2(cases.size() >= 60, "golden data missing");
        std::size_t samples = 0;
        int closed = 0, clamped = 0, function = 0, largest = 0;
        for (const GoldenCase& c : cases) {
            const PiecewiseCurve curve = curves::test::buildOrFail(c.spec);
            Vec3 lo = c.spec.points[0], hi = lo;
            for (const Vec3& p : c.spec.points) {
                lo = lo.cwiseMin(p);
                hi = hi.cwiseMax(p);
            }
            const double tol = 1e-10 * std::max(1.0, (hi - lo).norm());
            for (const auto& s : c.samples) {
                const Vec3 got = curve.point(s.segment, s.t);
                QVERIFY2((got - s.p).norm() <= tol,
                         qPrintable(QString("%1, segment %2, t = %3: %4 vs %5").arg(QString::fromStdString(c.name)).arg(s.segment).arg(s.t)
                                        .arg(curves::test::text(got).data(), curves::test::text(s.p).data())));
                ++samples;
            }
            closed += c.spec.closed;
            clamped += c.spec.start.type == EndCondition::Type::Clamped;
            function += c.spec.kind == CurveKind::Function;
            largest = std::max(largest, int(c.spec.points.size()));
        }
        QVERIFY(samples > 5000);
        QVERIFY(closed > 10 && clamped > 10 && function > 10);
        QCOMPARE(largest, 200);
    }
};

QTEST_APPLESS_MAIN(Golden)
#include "tst_golden.moc"
