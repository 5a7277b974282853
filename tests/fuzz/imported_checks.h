#pragma once
// What every importer's fuzz target asks of the curves it made: finite points within the
// loader's ±1e12, curves the engine accepts when the importer promises them (SVG's Béziers), and
// a project of them that saves and loads back equal. Any failure aborts, a crash to libFuzzer.

#include "io/project_reader.h"
#include "io/project_writer.h"

#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace curves::fuzz {

[[noreturn]] inline void fail(const char* target, const char* what, const QString& detail = {})
{
    std::fprintf(stderr, "%s: %s %s\n", target, what, qPrintable(detail));
    std::abort();
}

inline void checkImportedCurves(const char* target, const std::vector<model::CurveData>& curves, bool mustSolve)
{
    model::Project project;
    project.curves = curves;
    for (const model::CurveData& c : curves) {
        if (c.spec.points.empty())
            fail(target, "a curve without points:", c.name);
        for (const engine::Vec3& p : c.spec.points)
            if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z()) || std::abs(p.x()) > io::maxCoordinate ||
                std::abs(p.y()) > io::maxCoordinate || std::abs(p.z()) > io::maxCoordinate)
                fail(target, "a point is not finite or beyond the loader's limit in", c.name);
        if (!std::isfinite(c.style.width) || !(c.style.width > 0))
            fail(target, "a stroke width is not a positive number in", c.name);
    }
    if (mustSolve)
        if (const auto problem = io::firstUnsolvableCurve(project, QStringLiteral("fuzz")))
            fail(target, "an imported curve the engine refuses:", problem->text());
    auto back = io::readProject(io::writeProject(project), QStringLiteral("fuzz-saved"));
    const auto* loaded = std::get_if<io::LoadedProject>(&back);
    if (!loaded)
        fail(target, "the imported curves do not load back:", std::get<io::Error>(back).text());
    if (!(loaded->project == project))
        fail(target, "the imported curves changed through save and load");
}

}  // namespace curves::fuzz
