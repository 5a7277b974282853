#include "view/object_snap.h"

#include "engine/analysis.h"

#include <QCoreApplication>
#include <QLineF>

#include <Eigen/Dense>

#include <algorithm>
#include <cmath>

namespace curves::view {

namespace {

using Kind = SnapTarget::Kind;

struct Near {
    const engine::PiecewiseCurve* curve;
    int segment;
    double t;
};

// Newton's method on A(s) - B(u) = 0 in the view's plane, from two nearby places, each kept in
// its segment; the crossing, or nothing when it does not converge there.
std::optional<engine::Vec3> crossing(const Projection& view, Near a, Near b)
{
    const auto flat = [&view](const engine::Vec3& v) { return Eigen::Vector2d(v[view.horizontal()], v[view.vertical()]); };
    for (int i = 0; i < 30; ++i) {
        const Eigen::Vector2d f = flat(a.curve->point(a.segment, a.t)) - flat(b.curve->point(b.segment, b.t));
        if (f.norm() < 1e-12 * (1.0 + flat(a.curve->point(a.segment, a.t)).norm()))
            return a.curve->point(a.segment, a.t);
        Eigen::Matrix2d j;
        j.col(0) = flat(a.curve->derivative(a.segment, a.t));
        j.col(1) = -flat(b.curve->derivative(b.segment, b.t));
        if (!(std::abs(j.determinant()) > 1e-300))
            return std::nullopt;  // parallel there: no single crossing
        const Eigen::Vector2d step = j.partialPivLu().solve(f);
        a.t = std::clamp(a.t - step.x(), 0.0, 1.0);
        b.t = std::clamp(b.t - step.y(), 0.0, 1.0);
    }
    return std::nullopt;
}

// The place of a segment halfway along its length: Newton's method on s(t) = half, s'(t) = |P'(t)|
// (a few arc-length integrals on every mouse move, not the forty of a bisection).
double midLength(const engine::PiecewiseCurve& curve, int segment)
{
    const double whole = engine::arcLength(curve, segment);
    double t = 0.5;
    for (int i = 0; i < 8 && whole > 0.0; ++i) {
        const double f = engine::arcLength(curve, segment, 0.0, segment, t) - 0.5 * whole;
        const double speed = curve.derivative(segment, t).norm();
        if (std::abs(f) <= 1e-13 * whole || !(speed > 0.0))
            break;
        t = std::clamp(t - f / speed, 0.0, 1.0);
    }
    return t;
}

}  // namespace

QString snapKindName(SnapTarget::Kind kind)
{
    const char* names[] = {"end", "point", "intersection", "midpoint", "nearest"};
    return QCoreApplication::translate("ObjectSnap", names[static_cast<int>(kind)]);
}

std::optional<SnapTarget> findObjectSnap(const model::Document& document, const Projection& view, const QPointF& at,
                                         double radius, const SnapExclusion& exclusion)
{
    std::optional<SnapTarget> best;
    double bestDistance = radius;
    const auto offer = [&](Kind kind, const engine::Vec3& point) {
        const QPointF p = view.toScene(point);
        const double d = QLineF(p, at).length();
        // a better kind wins within the radius; the same kind, the nearer
        if (d <= radius && (!best || kind < best->kind || (kind == best->kind && d < bestDistance))) {
            best = SnapTarget{kind, p, point};
            bestDistance = d;
        }
    };
    std::vector<Near> nearCurves;
    const engine::Vec3 query = view.fromScene(at);
    for (int row = 0; row < document.curveCount(); ++row) {
        const model::CurveData& c = document.curveAt(row);
        if (!c.visible || c.spec.points.size() > maxSnapPoints)
            continue;
        const bool own = c.id == exclusion.curve;
        const auto& points = c.spec.points;
        const int n = static_cast<int>(points.size());
        for (int i = 0; i < n; ++i) {
            if (c.spec.kind == engine::CurveKind::Bezier && i % 3 != 0)
                continue;  // handles are not places on the drawing
            if (own && std::find(exclusion.points.begin(), exclusion.points.end(), i) != exclusion.points.end())
                continue;
            const bool end = !c.spec.closed && (i == 0 || i == n - 1);
            offer(end ? Kind::End : Kind::Point, points[std::size_t(i)]);
        }
        const engine::PiecewiseCurve* curve = document.solved(c.id);
        if (own || !curve || curve->segmentCount() == 0)
            continue;  // a dragged curve moves under the cursor: its own geometry is no target
        const auto nearest = engine::nearestPoint(*curve, query, view.depth());
        if (!nearest || nearest->distance > radius)
            continue;
        offer(Kind::Nearest, nearest->point);
        nearCurves.push_back({curve, nearest->segment, nearest->t});
        // midpoints of the segments around the nearest place
        for (int s = std::max(0, nearest->segment - 1); s <= std::min(curve->segmentCount() - 1, nearest->segment + 1); ++s)
            offer(Kind::Middle, curve->point(s, midLength(*curve, s)));
    }
    for (std::size_t i = 0; i < nearCurves.size(); ++i)
        for (std::size_t j = i + 1; j < nearCurves.size(); ++j)
            if (const auto p = crossing(view, nearCurves[i], nearCurves[j]))
                offer(Kind::Intersection, *p);
    return best;
}

}  // namespace curves::view
