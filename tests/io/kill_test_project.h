#pragma once
// The project tst_save_kill and its save_worker agree on: `points` points on one Catmull-Rom
// curve, in two versions 'A' and 'B' that differ in every coordinate, so a file torn between them
// (or truncated) cannot pass for either.

#include "model/project.h"

#include <cmath>

namespace curves::test {

inline model::Project killTestProject(int points, char version)
{
    model::Project p;
    p.title = QStringLiteral("kill test, version ") + QLatin1Char(version);
    model::CurveData c;
    c.name = QStringLiteral("spiral");
    c.spec.kind = engine::CurveKind::CatmullRom;
    const double offset = version == 'A' ? 0.0 : 0.5;
    c.spec.points.reserve(std::size_t(points));
    for (int i = 0; i < points; ++i) {
        const double r = 1.0 + 1e-3 * i + offset, a = 0.01 * i;
        c.spec.points.emplace_back(r * std::cos(a), r * std::sin(a), 0.0);
    }
    p.curves.push_back(std::move(c));
    return p;
}

}  // namespace curves::test
