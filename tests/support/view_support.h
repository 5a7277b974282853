#pragma once
// A canvas without the main window for view tests: a document of three curves (a long
// Catmull-Rom of 300 points, a Bézier, a closed cardinal spline), its editor and selection, the
// scene and a shown view, offscreen.

#include "model/document.h"
#include "model/editor.h"
#include "model/selection.h"
#include "support/model_support.h"
#include "view/curve_path_item.h"
#include "view/curve_scene.h"
#include "view/curve_view.h"

#include <QGraphicsItem>
#include <QTest>

#include <cmath>
#include <memory>

namespace curves::test {

inline std::vector<Vec3> wave(int n, double dx, double amplitude)
{
    std::vector<Vec3> points;
    for (int i = 0; i < n; ++i)
        points.push_back(Vec3(i * dx, amplitude * std::sin(i * 0.7) + (i % 3) * 0.4, 0));
    return points;
}

struct Canvas {
    model::Document doc;
    model::Editor editor{doc};
    model::Selection selection{doc};
    std::unique_ptr<view::CurveScene> scene;
    std::unique_ptr<view::CurveView> view;

    Canvas()
    {
        using engine::CurveKind;
        model::Project p;
        p.curves.push_back(makeCurve(CurveKind::CatmullRom, wave(300, 1.0, 6.0), QStringLiteral("Long")));
        p.curves.push_back(makeCurve(CurveKind::Bezier, {Vec3(0, -20, 0), Vec3(40, -5, 0), Vec3(80, -40, 0), Vec3(120, -20, 0)}));
        p.curves.push_back(makeCurve(CurveKind::Cardinal, wave(40, 3.0, 10.0)));
        p.curves.back().spec.closed = true;
        doc.reset(p);
        scene = std::make_unique<view::CurveScene>(doc, editor, selection);
        view = std::make_unique<view::CurveView>(scene.get());
        view->resize(640, 420);
        view->show();
        if (!QTest::qWaitForWindowExposed(view.get()))
            qWarning("the canvas was not exposed");
        selection.setCurrentCurve(doc.curveAt(0).id);
        view->zoomToFit();
    }
    ~Canvas()
    {
        view.reset();
        scene.reset();  // before the document and selection it observes
    }

    [[nodiscard]] view::CurvePathItem* itemOf(model::CurveId id) const
    {
        return scene->itemOf(id);
    }
};

}  // namespace curves::test
