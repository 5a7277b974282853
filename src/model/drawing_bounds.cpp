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

}  // namespace curves::model
