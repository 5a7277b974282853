#include "bench_projects.h"

#include "bench_data.h"

#include "io/project_file.h"

#include <QDir>
#include <QFileInfo>
#include <QTemporaryDir>

#include <cstdio>
#include <cstdlib>
#include <random>

namespace curves::bench {

const char* benchKindName(BenchKind kind)
{
    switch (kind) {
    case BenchKind::NaturalOpen: return "natural";
    case BenchKind::NaturalClosed: return "natural-closed";
    case BenchKind::Function: return "function";
    case BenchKind::CatmullRom: return "catmull-rom";
    case BenchKind::Bezier: return "bezier";
    case BenchKind::BSpline: return "bspline";
    case BenchKind::Hobby: return "hobby";
    }
    return "";
}

model::Project oneCurveProject(BenchKind kind, int n)
{
    model::CurveData c;
    c.name = QStringLiteral("Outline");
    engine::CurveSpec& spec = c.spec;
    spec.parameterization = engine::Parameterization::Chordal;
    switch (kind) {
    case BenchKind::NaturalOpen:
    case BenchKind::NaturalClosed:
        spec.kind = engine::CurveKind::Natural;
        spec.closed = kind == BenchKind::NaturalClosed;
        spec.points = smoothPath(n);
        break;
    case BenchKind::Function:  // a graph: x increases by 1..3 a point
        spec.kind = engine::CurveKind::Function;
        spec.parameterization = engine::Parameterization::Uniform;
        spec.points = smoothPath(n);
        for (int i = 1; i < n; ++i)
            spec.points[std::size_t(i)].x() = spec.points[std::size_t(i - 1)].x() + 1.0 + double(i % 3);
        break;
    case BenchKind::CatmullRom:
        spec.kind = engine::CurveKind::CatmullRom;
        spec.parameterization = engine::Parameterization::Centripetal;
        spec.points = smoothPath(n);
        break;
    case BenchKind::Bezier:
        spec.kind = engine::CurveKind::Bezier;
        spec.parameterization = engine::Parameterization::Uniform;
        spec.points = smoothPath(n - (n - 1) % 3);
        break;
    case BenchKind::BSpline:
        spec.kind = engine::CurveKind::BSpline;
        spec.parameterization = engine::Parameterization::Uniform;
        spec.points = smoothPath(n);
        break;
    case BenchKind::Hobby:  // planar: the path's z dropped
        spec.kind = engine::CurveKind::Hobby;
        spec.parameterization = engine::Parameterization::Uniform;
        spec.points = smoothPath(n);
        for (engine::Vec3& p : spec.points)
            p.z() = 0.0;
        break;
    }
    model::Project project;
    project.curves.push_back(std::move(c));
    return project;
}

model::Project manyCurvesProject(int m)
{
    static constexpr engine::CurveKind kinds[] = {engine::CurveKind::Natural, engine::CurveKind::CatmullRom,
                                                  engine::CurveKind::Cardinal, engine::CurveKind::BSpline};
    std::mt19937_64 rng(14);
    std::uniform_int_distribution<int> count(4, 10);
    std::uniform_real_distribution<double> jitter(-3.0, 3.0);
    const int columns = 1 + int(std::sqrt(double(m)));
    model::Project project;
    project.curves.reserve(std::size_t(m));
    for (int i = 0; i < m; ++i) {
        model::CurveData c;
        c.name = QStringLiteral("Curve %1").arg(i + 1);
        c.spec.kind = kinds[i % 4];
        c.spec.parameterization = engine::Parameterization::Centripetal;
        c.style.color = model::paletteColor(i);
        const double x0 = 40.0 * (i % columns), y0 = 40.0 * (i / columns);
        const int n = count(rng);
        for (int k = 0; k < n; ++k)
            c.spec.points.emplace_back(x0 + 3.0 * k + jitter(rng), y0 + jitter(rng), 0.0);
        project.curves.push_back(std::move(c));
    }
    return project;
}

namespace {
QTemporaryDir& folder()
{
    static QTemporaryDir dir(QDir::tempPath() + QStringLiteral("/curvedesigner-bench-XXXXXX"));
    return dir;
}
}  // namespace

QString outputPath(const QString& name)
{
    return folder().filePath(name);
}

QString projectFile(const QString& name, const model::Project& project)
{
    const QString path = outputPath(name);
    if (!QFileInfo::exists(path)) {
        if (const auto error = io::saveProject(path, project)) {
            std::fprintf(stderr, "bench: %s\n", qPrintable(error->text()));
            std::exit(1);
        }
    }
    return path;
}

}  // namespace curves::bench
