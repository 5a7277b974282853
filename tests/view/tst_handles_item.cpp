// The handles of the current curve: a handle is found within a few pixels of the cursor and not
// beyond; a Hermite tangent's knob wins over the point it covers; a rubber band finds the points
// inside it; and whether markers are drawn depends on how many lie in the whole view, never on
// how much of it one repaint covers (else a partial repaint would draw what a full one hides);
// a handle's line is drawn wherever a repaint crosses it.

#include "support/model_support.h"
#include "view/handles_item.h"

#include <QImage>
#include <QPainter>
#include <QStyleOptionGraphicsItem>

using namespace curves;
using engine::CurveKind;
using engine::Vec3;

namespace {

int inkedPixels(const QImage& image)
{
    int n = 0;
    for (int y = 0; y < image.height(); ++y)
        for (int x = 0; x < image.width(); ++x)
            n += image.pixel(x, y) != qRgb(255, 255, 255) ? 1 : 0;
    return n;
}

}  // namespace

class HandlesItemTest final : public QObject {
    Q_OBJECT

private:
    model::Document doc;
    model::Selection selection{doc};

    // Paints `item` into a 400 x 400 image of the scene square (0, -100)..(100, 0), exposing `exposed`.
    QImage painted(view::HandlesItem& item, const QRectF& exposed)
    {
        QImage image(400, 400, QImage::Format_RGB32);
        image.fill(Qt::white);
        QPainter painter(&image);
        painter.setWorldTransform(QTransform::fromScale(4, 4) * QTransform::fromTranslate(0, 400));
        item.setPixelSize(0.25);
        QStyleOptionGraphicsItem option;
        option.exposedRect = exposed;
        item.paint(&painter, &option, nullptr);
        return image;
    }

private slots:
    void aHandleIsFoundWithinAFewPixels()
    {
        model::Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::Hermite, {Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(20, 5, 0)}));
        p.curves.front().spec.tangents = {Vec3(0.3, 0, 0), Vec3(0, 30, 0), Vec3(1, 0, 0)};
        doc.reset(p);
        view::HandlesItem item(doc, selection);
        item.setCurve(doc.curveAt(0).id);
        item.setPixelSize(0.1);  // ten pixels a unit
        const auto near = item.handleAt(view::topView.toScene(Vec3(10.3, 0.2, 0)));
        QVERIFY(near && near->kind == view::HandleRef::Kind::Point && near->index == 1);
        QVERIFY(!item.handleAt(view::topView.toScene(Vec3(15, 0, 0))));
        // point 0's knob at p + m/3 = (0.1, 0) covers the point itself: the knob wins
        const auto knob = item.handleAt(view::topView.toScene(Vec3(0.1, 0, 0)));
        QVERIFY(knob && knob->kind == view::HandleRef::Kind::Tangent && knob->index == 0);
        const auto far = item.handleAt(view::topView.toScene(Vec3(10, 10, 0)));  // point 1's knob at (10, 10)
        QVERIFY(far && far->kind == view::HandleRef::Kind::Tangent && far->index == 1);
        QCOMPARE(item.pointsIn(QRectF(view::topView.toScene(Vec3(5, 6, 0)), view::topView.toScene(Vec3(25, -1, 0))).normalized()), (std::vector<int>{1, 2}));
    }

    void theDensityDecisionDoesNotDependOnTheRepaintedArea()
    {
        std::vector<Vec3> dense;
        for (int i = 0; i < 5000; ++i)  // 5000 points in the view: more than denseThreshold
            dense.push_back(Vec3(0.02 * i, 50 + 40 * std::sin(i * 0.01), 0));
        model::Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::CatmullRom, dense));
        p.curves.push_back(curves::test::makeCurve(CurveKind::CatmullRom, {Vec3(10, 10, 0), Vec3(50, 50, 0), Vec3(90, 20, 0)}));
        doc.reset(p);
        view::HandlesItem item(doc, selection);
        item.setCurve(doc.curveAt(0).id);
        QCOMPARE(inkedPixels(painted(item, QRectF(0, -100, 100, 100))), 0);
        QCOMPARE(inkedPixels(painted(item, QRectF(10, -60, 5, 5))), 0);  // a small repaint, few points in it: still hidden
        item.setCurve(doc.curveAt(1).id);
        QVERIFY(inkedPixels(painted(item, QRectF(0, -100, 100, 100))) > 50);  // few points: markers drawn
    }

    // Within a run of points nearer each other than a marker can be told apart, the markers are
    // neither drawn nor grabbed, unless selected; a point with room on one side keeps its marker,
    // and so does a Bézier anchor whose handle lies on it (its neighbours are anchors).
    void crowdedMarkersAreNeitherDrawnNorGrabbed()
    {
        std::vector<Vec3> points;
        for (int i = 0; i < 40; ++i)  // 0.5 units apart: 2 pixels at 4 pixels a unit
            points.push_back(Vec3(10 + 0.5 * i, 50, 0));
        points.push_back(Vec3(60, 50, 0));  // 40 pixels beyond the run's end
        model::Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::CatmullRom, points));
        doc.reset(p);
        view::HandlesItem item(doc, selection);
        item.setCurve(doc.curveAt(0).id);
        const QRectF run(12, -52, 12, 4);  // the middle of the run, clear of both ends' markers
        QCOMPARE(inkedPixels(painted(item, run)), 0);
        QVERIFY(item.isCrowded(20));
        QVERIFY(!item.handleAt(view::topView.toScene(points[20])));
        QVERIFY(!item.isCrowded(39) && !item.isCrowded(40));  // the run's last point and the lone one
        const auto last = item.handleAt(view::topView.toScene(points[40]));
        QVERIFY(last && last->index == 40);
        QCOMPARE(item.pointsIn(QRectF(view::topView.toScene(Vec3(14.9, 51, 0)), view::topView.toScene(Vec3(15.1, 49, 0))).normalized()), (std::vector<int>{10}));
        selection.setCurrentCurve(doc.curveAt(0).id);
        selection.selectPoints({20});
        QVERIFY(!item.isCrowded(20));
        QVERIFY(inkedPixels(painted(item, run)) > 20);  // the selected one is drawn
        const auto picked = item.handleAt(view::topView.toScene(points[20]));
        QVERIFY(picked && picked->index == 20);
        selection.clearPoints();
        item.setPixelSize(0.01);  // zoomed in: 50 pixels apart
        QVERIFY(!item.isCrowded(20));

        // a Bézier anchor whose out handle lies on it: the handle is 0 pixels away, the anchors 40
        model::Project b;
        b.curves.push_back(curves::test::makeCurve(CurveKind::Bezier, {Vec3(10, 10, 0), Vec3(10, 10, 0), Vec3(15, 20, 0), Vec3(20, 10, 0)}));
        doc.reset(b);
        item.setCurve(doc.curveAt(0).id);
        item.setPixelSize(0.25);
        QVERIFY(!item.isCrowded(0) && !item.isCrowded(1) && !item.isCrowded(3));
    }

    // A repaint of an area that a handle's line crosses, neither end inside it (under a rubber
    // band or the Transform frame), draws the line there: no gap is left in it.
    void aLineCrossingTheRepaintedAreaIsDrawn()
    {
        model::Project p;
        p.curves.push_back(curves::test::makeCurve(CurveKind::Bezier, {Vec3(10, 10, 0), Vec3(90, 90, 0), Vec3(90, 10, 0), Vec3(95, 10, 0)}));
        doc.reset(p);
        view::HandlesItem item(doc, selection);
        item.setCurve(doc.curveAt(0).id);
        const QRectF middle(45, -55, 10, 10);  // around (50, 50), half way along the first handle's line
        const QImage image = painted(item, middle);
        int inked = 0;
        for (int y = 4 * 45; y < 4 * 55; ++y)
            for (int x = 4 * 45; x < 4 * 55; ++x)
                inked += image.pixel(x, y) != qRgb(255, 255, 255) ? 1 : 0;
        QVERIFY2(inked > 10, qPrintable(QString::number(inked)));
    }
};

QTEST_MAIN(HandlesItemTest)
#include "tst_handles_item.moc"
