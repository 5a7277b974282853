#include "model/drawing_bounds.h"

namespace curves::model {

engine::Box visibleDrawingBox(const Document& document)
{
    engine::Box box;
    for (const CurveData& c : document.project().curves) {
        if (!c.visible)
            continue;
        if (const engine::PiecewiseCurve* solved = document.solved(c.id))
            box.include(engine::controlBox(solved->bezier()));
        box.include(engine::boundingBox(std::span<const engine::Vec3>(c.spec.points)));
    }
    return box;
}

engine::Box shapeTargetBox(const Document& document, const Selection::ShapeTarget& target)
{
    engine::Box box;
    if (const CurveData* c = document.curve(target.pointsOf)) {
        for (int i : target.points)
            box.include(c->spec.points[std::size_t(i)]);
        return box;
    }
    for (CurveId id : target.curves) {
        if (const engine::PiecewiseCurve* solved = document.solved(id))
            box.include(engine::boundingBox(*solved));
        else if (const CurveData* c = document.curve(id))
            box.include(engine::boundingBox(std::span<const engine::Vec3>(c->spec.points)));
    }
    return box;
}

}  // namespace curves::model
