// The 3-D view's camera, in both projections: toScreen and rayThrough agree (a point lies on the
// ray through where it appears), a move on screen moves a point in the plane facing the viewer and
// lands it exactly there, zoom keeps the point under the cursor, pan follows the cursor, Fit puts
// the whole box in view, the standard views are the engine's, and points behind the eye vanish.

#include "view/space_camera.h"

#include <Eigen/Geometry>

#include <QTest>

#include <cmath>
#include <numbers>
#include <random>

using namespace curves;
using engine::Vec3;
using view::SpaceCamera;

namespace {

SpaceCamera camera(bool perspective)
{
    SpaceCamera c;
    c.azimuth = 0.6;
    c.elevation = 0.35;
    c.target = Vec3(5, -3, 2);
    c.zoom = 7.5;
    c.perspective = perspective;
    c.distance = 120;
    c.viewport = QSizeF(640, 480);
    return c;
}

double apart(const QPointF& a, const QPointF& b)
{
    return std::hypot(a.x() - b.x(), a.y() - b.y());
}

}  // namespace

class SpaceCameraTest final : public QObject {
    Q_OBJECT

private slots:
    void aPointLiesOnTheRayThroughWhereItAppears()
    {
        std::mt19937_64 rng(3);
        std::uniform_real_distribution<double> u(-30, 30);
        for (const bool perspective : {false, true}) {
            const SpaceCamera c = camera(perspective);
            for (int i = 0; i < 200; ++i) {
                const Vec3 p(u(rng), u(rng), u(rng));
                const auto seen = c.toScreen(p);
                QVERIFY(seen);
                const SpaceCamera::Ray ray = c.rayThrough(*seen);
                QVERIFY(std::abs(ray.direction.norm() - 1.0) < 1e-12);
                const Vec3 offset = p - ray.origin;
                QVERIFY((offset - offset.dot(ray.direction) * ray.direction).norm() < 1e-9);  // on the line
            }
        }
    }

    void aScreenMoveMovesThePointInThePlaneFacingTheViewerExactly()
    {
        for (const bool perspective : {false, true}) {
            const SpaceCamera c = camera(perspective);
            const Vec3 p(12, 4, -7);
            const QPointF delta(37.25, -18.5);
            const Vec3 q = c.movedOnScreen(p, delta);
            QVERIFY(std::abs((q - p).dot(c.orientation().toward())) < 1e-12);
            QVERIFY(apart(*c.toScreen(q), *c.toScreen(p) + delta) < 1e-9);
        }
    }

    void zoomKeepsTheTargetPlanePointUnderTheCursorAndPanFollowsIt()
    {
        SpaceCamera c = camera(false);
        const QPointF cursor(100, 380);
        const Vec3 under = c.rayThrough(cursor).origin;  // on the plane through the target
        c.zoomAt(cursor, 1.7);
        QCOMPARE(c.zoom, 7.5 * 1.7);
        QVERIFY(apart(*c.toScreen(under), cursor) < 1e-9);
        const Vec3 p(1, 2, 3);
        const QPointF before = *c.toScreen(p);
        c.pan(QPointF(-40, 25));
        QVERIFY(apart(*c.toScreen(p), before + QPointF(-40, 25)) < 1e-9);
    }

    void fitShowsTheWholeBox()
    {
        for (const bool perspective : {false, true}) {
            SpaceCamera c = camera(perspective);
            engine::Box box;
            box.include(Vec3(-100, 20, 0));
            box.include(Vec3(300, 80, 150));
            c.fit(box);
            for (int corner = 0; corner < 8; ++corner) {
                const Vec3 p((corner & 1 ? box.max : box.min).x(), (corner & 2 ? box.max : box.min).y(), (corner & 4 ? box.max : box.min).z());
                const auto seen = c.toScreen(p);
                QVERIFY(seen && QRectF(QPointF(0, 0), c.viewport).contains(*seen));
            }
        }
    }

    void anEmptyDrawingShowsTheSquareTheFlatViewsShow()
    {
        SpaceCamera c = camera(false);
        c.setView(engine::StandardView::Top);
        c.fit(engine::Box{});
        QCOMPARE(c.target, Vec3::Zero());
        const QPointF corner = *c.toScreen(Vec3(50, 50, 0)), centre = *c.toScreen(Vec3::Zero());
        QVERIFY(QRectF(QPointF(0, 0), c.viewport).contains(corner));
        QVERIFY(apart(corner, centre) > 0.3 * c.viewport.height());  // not a speck, not a close-up of a unit cube
        engine::Box point;
        point.include(Vec3(7, 8, 9));
        c.fit(point);
        QCOMPARE(c.target, Vec3(7, 8, 9));
        QVERIFY(std::isfinite(c.zoom) && c.zoom < 100);
    }

    void theStandardViewsAreTheEngines()
    {
        SpaceCamera c = camera(false);
        for (engine::StandardView v : engine::allStandardViews) {
            c.setView(v);
            QVERIFY((c.orientation().rows - engine::standardOrientation(v).rows).cwiseAbs().maxCoeff() < 1e-15);
        }
    }

    void orbitTurnsAndStopsAtThePoles()
    {
        SpaceCamera c = camera(false);
        const double azimuth = c.azimuth;
        c.orbit(QPointF(50, 0));
        QVERIFY(std::abs(c.azimuth - (azimuth - 50 * SpaceCamera::radiansPerPixel)) < 1e-12);
        c.orbit(QPointF(0, 100000));
        QCOMPARE(c.elevation, std::numbers::pi / 2);
        c.orbit(QPointF(0, -100000));
        QCOMPARE(c.elevation, -std::numbers::pi / 2);
    }

    void pointsAtOrBehindTheEyeAreNotShown()
    {
        const SpaceCamera c = camera(true);
        const Vec3 eye = c.target + c.orientation().toward() * c.distance;
        QVERIFY(!c.toScreen(eye));
        QVERIFY(!c.toScreen(eye + c.orientation().toward()));
        QVERIFY(c.toScreen(eye - c.orientation().toward()));
        QVERIFY(camera(false).toScreen(eye));  // orthographic: no eye
    }
};

QTEST_APPLESS_MAIN(SpaceCameraTest)
#include "tst_space_camera.moc"
