#include "view/curvature_comb.h"

#include "view/scene_coordinates.h"

#include <algorithm>
#include <cmath>

namespace curves::view {

namespace {

// The needle at (segment, t), or nothing where the curve has no direction (a cusp).
std::optional<CombNeedle> needleAt(const engine::PiecewiseCurve& curve, int segment, double t, const Projection& view)
{
    if (!(curve.derivative(segment, t).norm() > 1e-300))
        return std::nullopt;
    const double k = std::abs(engine::curvature(curve, segment, t));
    // where the curve is straight the normal is undefined (zero) and so is the needle
    const engine::Vec3 normal = engine::principalNormal(curve, segment, t);
    return CombNeedle{view.toScene(curve.point(segment, t)), view.sceneVector(normal), k};
}

// The length of a segment's control polygon in pixels: at least its length on screen.
double screenLength(const engine::PiecewiseCurve& curve, int segment, double pixel, const Projection& view)
{
    double length = 0.0;
    auto step = [&view](const engine::Vec3& a, const engine::Vec3& b) {
        const QPointF d = view.sceneVector(b - a);
        return std::hypot(d.x(), d.y());
    };
    for (const engine::CubicBezier& z : curve.segmentPieces(segment))
        length += step(z.p0, z.c1) + step(z.c1, z.c2) + step(z.c2, z.p3);
    return length / pixel;
}

}  // namespace

CombRun sampleComb(const engine::PiecewiseCurve& curve, int first, int count, double pixel, const Projection& view)
{
    CombRun run;
    const int segments = curve.segmentCount();
    if (segments == 0 || count <= 0)
        return run;
    auto add = [&run](std::vector<CombNeedle>& to, const std::optional<CombNeedle>& n) {
        if (!n)
            return;
        to.push_back(*n);
        run.maxCurvature = std::max(run.maxCurvature, std::abs(n->curvature));
    };
    if (first > 0 || curve.closed())
        if (auto n = needleAt(curve, (first - 1 + segments) % segments, 1.0, view))
            run.lead.push_back(*n);
    double travelled = combSpacingPixels;  // pixels since the last needle: the first segment gets one
    for (int s = first; s < first + count && s < segments; ++s) {
        const double length = screenLength(curve, s, pixel, view);
        if (length >= 2.0 * combSpacingPixels) {
            // a segment long on screen: evenly in t, both ends included (a curvature jump shows)
            const int n = std::clamp(int(std::ceil(length / combSpacingPixels)), 2, maxNeedlesPerSegment);
            for (int j = 0; j <= n; ++j)
                add(run.needles, needleAt(curve, s, double(j) / n, view));
            travelled = 0.0;
        } else if (travelled + length >= combSpacingPixels || s == first + count - 1) {
            // short segments: one needle every few pixels, and one at the end of the run
            add(run.needles, needleAt(curve, s, s == first + count - 1 ? 1.0 : 0.0, view));
            travelled = 0.0;
        } else {
            travelled += length;
        }
    }
    return run;
}

QPainterPath combPath(const CombRun& run, double scale)
{
    QPainterPath path;
    if (run.needles.empty())
        return path;
    for (const CombNeedle& n : run.needles) {
        path.moveTo(n.base);
        path.lineTo(n.tip(scale));
    }
    const CombNeedle& start = run.lead.empty() ? run.needles.front() : run.lead.front();
    path.moveTo(start.tip(scale));
    for (const CombNeedle& n : run.needles)
        path.lineTo(n.tip(scale));
    return path;
}

}  // namespace curves::view
