#include "io/sample_csv.h"

#include "engine/piecewise_curve.h"
#include "io/project_reader.h"
#include "io/project_writer.h"

namespace curves::io {

std::optional<Error> writeSamples(const model::Project& project, int perSegment, QIODevice& out, const QString& source)
{
    if (auto problem = firstUnsolvableCurve(project, source))
        return problem;
    bool threeD = false;
    for (const model::CurveData& c : project.curves)
        threeD = threeD || c.spec.dimension == 3;
    QByteArray buffer = threeD ? "curve,segment,t,x,y,z\n" : "curve,segment,t,x,y\n";
    constexpr qsizetype chunk = 1 << 20;
    for (std::size_t i = 0; i < project.curves.size(); ++i) {
        const engine::BuildResult built = engine::PiecewiseCurve::build(project.curves[i].spec);
        const auto& curve = std::get<engine::PiecewiseCurve>(built);
        const QByteArray prefix = QByteArray::number(qulonglong(i)) + ',';
        curve.forEachSample(perSegment, [&](int segment, double t, const engine::Vec3& p) {
            buffer += prefix + QByteArray::number(segment) + ',' + formatNumber(t) + ',' + formatNumber(p.x()) + ',' +
                      formatNumber(p.y());
            if (threeD)
                buffer += ',' + formatNumber(p.z());
            buffer += '\n';
            if (buffer.size() >= chunk) {
                out.write(buffer);
                buffer.clear();
            }
        });
    }
    out.write(buffer);
    return std::nullopt;
}

}  // namespace curves::io
