// The pieces a writer makes a block at a time (engine/piece_source.h) are bit for bit the pieces
// PiecewiseCurve::build() gives, for every kind, open and closed, in the plane and in space, with
// natural and clamped ends, across block boundaries; a spec build() refuses is refused with the
// same error, and a curve whose pieces overflow is refused.

#include "engine/piece_source.h"
#include "support/engine_support.h"

using namespace curves::engine;
using curves::test::buildOrFail;
using curves::test::randomSpec;

namespace {

std::vector<CubicBezier> allPieces(const PieceSource& source)
{
    std::vector<CubicBezier> all;
    std::size_t blocks = 0;
    source.forEachBlock([&](std::span<const CubicBezier> block) {
        QVERIFY(!block.empty() && block.size() <= PieceSource::blockSize);
        all.insert(all.end(), block.begin(), block.end());
        ++blocks;
    });
    if (blocks != (source.size() + PieceSource::blockSize - 1) / PieceSource::blockSize)
        QTest::qFail("a block was missing or extra", __FILE__, __LINE__);
    return all;
}

PieceSource makeOrFail(const CurveSpec& spec)
{
    PieceSourceResult r = PieceSource::make(spec);
    if (const auto* e = std::get_if<SpecError>(&r))
        QTest::qFail(("make failed: " + e->describe()).c_str(), __FILE__, __LINE__);
    return std::get<PieceSource>(std::move(r));
}

}  // namespace

class PieceSourceTest final : public QObject {
    Q_OBJECT
private slots:
    void piecesEqualTheBuiltCurve()
    {
        std::mt19937_64 rng(15);
        int cases = 0;
        for (CurveKind kind : allCurveKinds)
            for (bool closed : {false, true})
                for (int dimension : {2, 3})
                    for (bool clamped : {false, true})
                        for (int n : {3, 4, 9, 5000, 9000}) {
                            if (kind == CurveKind::Polynomial && n > 9)
                                continue;  // a polynomial through thousands of points is refused
                            CurveSpec spec = randomSpec(rng, kind, closed, n, dimension);
                            spec.parameterization = allParameterizations[std::size_t(cases) % 3];
                            if (clamped) {
                                spec.start = {EndCondition::Type::Clamped, Vec3(1.5, -2.0, 0.0), 0.7};
                                spec.end = {EndCondition::Type::Clamped, Vec3(-3.0, 0.5, 0.0), -1.2};
                            }
                            const PiecewiseCurve built = buildOrFail(spec);
                            const PieceSource source = makeOrFail(spec);
                            const QByteArray what = QByteArray(kindName(kind).data()) + (spec.closed ? " closed" : " open") +
                                                    " n=" + QByteArray::number(n) + " d=" + QByteArray::number(spec.dimension);
                            QVERIFY2(source.size() == built.bezier().size(), what);
                            QVERIFY2(allPieces(source) == built.bezier(), what);  // exactly: operator== on doubles
                            QCOMPARE(source.isExact(), built.isExact());
                            QCOMPARE(source.approximationError(), built.approximationError());
                            std::vector<CubicBezier> some;
                            const std::size_t first = source.size() / 3;
                            const std::size_t count = std::min<std::size_t>(2, source.size() - first);
                            source.piecesInto(first, count, some);
                            QVERIFY2(some == std::vector<CubicBezier>(built.bezier().begin() + std::ptrdiff_t(first),
                                                                       built.bezier().begin() + std::ptrdiff_t(first + count)),
                                     what);
                            ++cases;
                        }
        QVERIFY(cases > 250);
    }

    void refusesWhatBuildRefuses()
    {
        std::mt19937_64 rng(16);
        std::vector<CurveSpec> bad;
        for (CurveKind kind : allCurveKinds) {
            CurveSpec repeated = randomSpec(rng, kind, false, 7, 2);
            repeated.points[3] = repeated.points[2];  // a zero knot interval, or x not increasing
            bad.push_back(repeated);
            CurveSpec tooFew = randomSpec(rng, kind, false, 7, 2);
            tooFew.points.resize(1);
            bad.push_back(tooFew);
            CurveSpec infinite = randomSpec(rng, kind, false, 7, 2);
            infinite.points[4].y() = std::numeric_limits<double>::infinity();
            bad.push_back(infinite);
            CurveSpec huge = randomSpec(rng, kind, false, 7, 2);
            for (Vec3& p : huge.points)
                p *= 1e307;  // finite points whose spline overflows
            bad.push_back(huge);
        }
        int refused = 0;
        for (const CurveSpec& spec : bad) {
            const BuildResult built = PiecewiseCurve::build(spec);
            const PieceSourceResult source = PieceSource::make(spec);
            const auto* builtError = std::get_if<SpecError>(&built);
            const auto* sourceError = std::get_if<SpecError>(&source);
            QCOMPARE(sourceError != nullptr, builtError != nullptr);
            if (builtError) {
                QCOMPARE(QString::fromStdString(sourceError->describe()), QString::fromStdString(builtError->describe()));
                ++refused;
            } else {
                QVERIFY(allPieces(std::get<PieceSource>(source)) == std::get<PiecewiseCurve>(built).bezier());
            }
        }
        QVERIFY2(refused >= 16, QByteArray::number(refused));
        for (CurveKind kind : {CurveKind::Natural, CurveKind::CatmullRom}) {  // finite points, differences that overflow
            CurveSpec far;
            far.kind = kind;
            far.parameterization = Parameterization::Uniform;
            far.points = {Vec3(0, 0, 0), Vec3(1.7e308, 0, 0), Vec3(-1.7e308, 0, 0), Vec3(0, 1, 0)};
            QVERIFY(std::holds_alternative<SpecError>(PiecewiseCurve::build(far)));
            const PieceSourceResult source = PieceSource::make(far);
            QVERIFY(std::holds_alternative<SpecError>(source));
            QCOMPARE(std::get<SpecError>(source), overflowError());
        }
    }
};

QTEST_GUILESS_MAIN(PieceSourceTest)
#include "tst_piece_source.moc"
