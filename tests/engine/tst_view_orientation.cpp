// The views of a 3-D drawing: each standard view is a right-handed orthonormal frame with the
// axes CAD programs give it, the isometric one is the matrix docs/views.md states, orbit angles
// reach the standard views and pass over the poles smoothly, and the view of a Bézier is exact.

#include "engine/view_orientation.h"

#include <Eigen/Geometry>

#include <QTest>

#include <cmath>
#include <numbers>

using namespace curves::engine;

namespace {
double distance(const ViewOrientation& a, const ViewOrientation& b)
{
    return (a.rows - b.rows).cwiseAbs().maxCoeff();
}
}  // namespace

class ViewOrientationTest final : public QObject {
    Q_OBJECT

private slots:
    void standardViewsAreRightHandedOrthonormalFrames()
    {
        for (StandardView v : allStandardViews) {
            const ViewOrientation o = standardOrientation(v);
            QVERIFY((o.rows * o.rows.transpose() - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff() < 1e-15);
            QVERIFY((o.right().cross(o.up()) - o.toward()).norm() < 1e-15);
            QVERIFY((o.unapply(o.apply(Vec3(1.5, -2.25, 7))) - Vec3(1.5, -2.25, 7)).norm() < 1e-14);
        }
    }

    void standardViewsShowTheirAxes()
    {
        const Vec3 p(1, 2, 3);
        QCOMPARE(standardOrientation(StandardView::Top).apply(p), Vec3(1, 2, 3));
        QCOMPARE(standardOrientation(StandardView::Front).apply(p), Vec3(1, 3, -2));  // x right, z up, from -y
        QCOMPARE(standardOrientation(StandardView::Right).apply(p), Vec3(2, 3, 1));   // y right, z up, from +x
        // the south-east isometric: x runs right and down, y right and up, z straight up
        const Vec3 iso = standardOrientation(StandardView::Iso).apply(p);
        QVERIFY(std::abs(iso.x() - (1 + 2) / std::sqrt(2.0)) < 1e-15);
        QVERIFY(std::abs(iso.y() - (-1 + 2 + 2 * 3) / std::sqrt(6.0)) < 1e-14);
        QVERIFY(std::abs(iso.z() - (1 - 2 + 3) / std::sqrt(3.0)) < 1e-15);
    }

    void namesRoundTrip()
    {
        for (StandardView v : allStandardViews)
            QCOMPARE(standardViewNamed(standardViewName(v)), std::optional<StandardView>(v));
        QVERIFY(!standardViewNamed("left").has_value());
    }

    void orbitAnglesReachTheStandardViews()
    {
        using std::numbers::pi;
        QVERIFY(distance(ViewOrientation::fromAngles(0, 0), standardOrientation(StandardView::Front)) < 1e-15);
        QVERIFY(distance(ViewOrientation::fromAngles(pi / 2, 0), standardOrientation(StandardView::Right)) < 1e-15);
        QVERIFY(distance(ViewOrientation::fromAngles(0, pi / 2), standardOrientation(StandardView::Top)) < 1e-15);
        QVERIFY(distance(ViewOrientation::fromAngles(pi / 4, std::atan(1 / std::sqrt(2.0))),
                         standardOrientation(StandardView::Iso)) < 1e-15);
        for (StandardView v : allStandardViews)
            QVERIFY(distance(ViewOrientation::lookingFrom(standardOrientation(v).toward() * 3.0), standardOrientation(v)) < 1e-15);
        QVERIFY(distance(ViewOrientation::lookingFrom(Vec3::Zero()), ViewOrientation{}) == 0.0);
    }

    void orbitOverThePoleHasNoJump()
    {
        // elevation through pi/2: the frame turns continuously (a step of 1e-3 rad moves no row
        // by more than about 1e-3)
        const double a = 0.7;
        for (double e = 1.5; e < 1.65; e += 1e-3)
            QVERIFY(distance(ViewOrientation::fromAngles(a, e), ViewOrientation::fromAngles(a, e + 1e-3)) < 2e-3);
    }

    void theViewOfABezierIsTheBezierOfItsViewedControlPoints()
    {
        const CubicBezier z{Vec3(0, 0, 0), Vec3(1, 3, -2), Vec3(4, -1, 5), Vec3(6, 2, 1)};
        const ViewOrientation o = ViewOrientation::fromAngles(0.4, -0.3);
        const CubicBezier seen = o.apply(z);
        for (double t = 0; t <= 1.0; t += 0.0625)
            QVERIFY((seen.point(t) - o.apply(z.point(t))).norm() < 1e-13);
        const std::vector<CubicBezier> pieces{z, z.reversed()};
        QCOMPARE(viewed(pieces, o).back(), o.apply(z.reversed()));
    }
};

QTEST_APPLESS_MAIN(ViewOrientationTest)
#include "tst_view_orientation.moc"
