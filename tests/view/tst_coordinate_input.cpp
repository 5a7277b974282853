// Typed coordinates: absolute in the view's plane (depth 0) or all three axes, steps from the
// last point (which keep its depth), polar absolute and relative, in every view; bad input names
// what is wrong.

#include "view/coordinate_input.h"

#include <QTest>

#include <cmath>

using namespace curves::view;
using curves::engine::Vec3;

namespace {

Vec3 parsed(const char* text, Plane plane = Plane::Top, const Vec3& last = Vec3(1, 2, 3))
{
    const ParsedCoordinates p = parseCoordinates(QString::fromUtf8(text), Projection{plane}, last);
    if (!p.point)
        QTest::qFail(qPrintable(QStringLiteral("refused %1: %2").arg(QString::fromUtf8(text), p.error)), __FILE__, __LINE__);
    return p.point.value_or(Vec3::Constant(-999));
}

bool near(const Vec3& a, const Vec3& b)
{
    return (a - b).norm() < 1e-12;
}

}  // namespace

class CoordinateInputTest final : public QObject {
    Q_OBJECT

private slots:
    void absoluteAndRelative()
    {
        QCOMPARE(parsed("10, 20"), Vec3(10, 20, 0));
        QCOMPARE(parsed("10 20"), Vec3(10, 20, 0));
        QCOMPARE(parsed(" -1.5 ; 2e3 "), Vec3(-1.5, 2000, 0));
        QCOMPARE(parsed("4, 5, 6"), Vec3(4, 5, 6));
        QCOMPARE(parsed("@10, -2"), Vec3(11, 0, 3));  // the last point's depth is kept
        QCOMPARE(parsed("@1, 1, 1"), Vec3(2, 3, 4));
        // the Front view's plane is x-z, the Right view's y-z
        QCOMPARE(parsed("10, 20", Plane::Front), Vec3(10, 0, 20));
        QCOMPARE(parsed("@10, 20", Plane::Right), Vec3(1, 12, 23));
    }

    void polar()
    {
        QVERIFY(near(parsed("10<90"), Vec3(0, 10, 0)));
        QVERIFY(near(parsed("2<0"), Vec3(2, 0, 0)));
        QVERIFY(near(parsed("@2<180"), Vec3(-1, 2, 3)));
        QVERIFY(near(parsed("@4 < 30", Plane::Front), Vec3(1 + 4 * std::cos(M_PI / 6), 2, 3 + 2)));
    }

    void badInputSaysWhatIsWrong()
    {
        const Projection top{Plane::Top};
        const Vec3 last = Vec3::Zero();
        const auto check = [&](const char* text, const char* says) {
            const ParsedCoordinates p = parseCoordinates(QString::fromUtf8(text), top, last);
            QVERIFY2(!p.point, text);
            QVERIFY2(p.error.contains(QString::fromUtf8(says)), qPrintable(p.error));
            QVERIFY(p.error.contains(QStringLiteral("@dx, dy")));  // and what is expected
        };
        check("", "Nothing typed");
        check("@", "Nothing typed");
        check("12", "1 numbers typed, 2 or 3 needed");
        check("1, 2, 3, 4", "4 numbers typed");
        check("1, x", "\"x\" is not a number");
        check("5<", "is not a distance<angle");
        check("1, nan", "\"nan\" is not a number");
        QVERIFY(startsCoordinates(QStringLiteral("7")) && startsCoordinates(QStringLiteral("@")) &&
                startsCoordinates(QStringLiteral("-")) && !startsCoordinates(QStringLiteral("a")) &&
                !startsCoordinates(QString()));
    }
};

QTEST_APPLESS_MAIN(CoordinateInputTest)
#include "tst_coordinate_input.moc"
