#pragma once
// Helpers for model tests: small documents and comparisons that print what differs.

#include "model/document.h"
#include "model/editor.h"

#include <QTest>

namespace curves::test {

using engine::Vec3;
using model::CurveData;
using model::CurveId;

inline CurveData makeCurve(engine::CurveKind kind, std::vector<Vec3> points, const QString& name = QStringLiteral("Curve"))
{
    CurveData c;
    c.name = name;
    c.spec.kind = kind;
    c.spec.points = std::move(points);
    if (kind == engine::CurveKind::Hermite)
        c.spec.tangents.assign(c.spec.points.size(), Vec3(1, 0.5, 0));
    return c;
}

inline std::vector<Vec3> zigzag(int n, double dx = 10.0)
{
    std::vector<Vec3> points;
    for (int i = 0; i < n; ++i)
        points.push_back(Vec3(i * dx, (i % 2) * 5.0 + i * 0.25, 0));
    return points;
}

// True if the document's cached geometry is exactly what a fresh build of every spec gives.
inline bool geometryIsFresh(const model::Document& doc)
{
    for (const CurveData& c : doc.project().curves) {
        const engine::BuildResult fresh = engine::PiecewiseCurve::build(c.spec);
        const auto* curve = std::get_if<engine::PiecewiseCurve>(&fresh);
        const engine::PiecewiseCurve* cached = doc.solved(c.id);
        if (bool(curve) != bool(cached))
            return false;
        if (curve && curve->bezier() != cached->bezier())
            return false;
        if (!curve && !(std::get<engine::SpecError>(fresh) == *doc.problem(c.id)))
            return false;
    }
    return true;
}

}  // namespace curves::test
