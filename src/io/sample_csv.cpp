#include "io/sample_csv.h"

#include "engine/piecewise_curve.h"
#include "io/project_reader.h"
#include "io/project_writer.h"

#include <QCoreApplication>
#include <QFileDevice>

namespace curves::io {

namespace {

// Says why the samples could not be written, and what to do.
Error writeError(const QIODevice& out)
{
    return {QCoreApplication::translate("SampleCsv", "standard output"), QString(),
            QCoreApplication::translate("SampleCsv", "the samples could not all be written (%1): free some space or write them elsewhere")
                .arg(out.errorString())};
}

}  // namespace

std::optional<Error> writeSamples(const model::Project& project, int perSegment, QIODevice& out, const QString& source)
{
    if (auto problem = firstUnsolvableCurve(project, source))
        return problem;
    bool threeD = false;
    for (const model::CurveData& c : project.curves)
        threeD = threeD || c.spec.dimension == 3;
    QByteArray buffer = threeD ? "curve,segment,t,x,y,z\n" : "curve,segment,t,x,y\n";
    constexpr qsizetype chunk = 1 << 20;
    bool written = true;  // every write checked: a full disk must not pass for a short CSV
    auto put = [&] {
        written = written && out.write(buffer) == buffer.size();
        buffer.clear();
    };
    for (std::size_t i = 0; i < project.curves.size() && written; ++i) {
        const engine::BuildResult built = engine::PiecewiseCurve::build(project.curves[i].spec);
        const auto& curve = std::get<engine::PiecewiseCurve>(built);
        const QByteArray prefix = QByteArray::number(qulonglong(i)) + ',';
        curve.forEachSample(perSegment, [&](int segment, double t, const engine::Vec3& p) {
            buffer += prefix + QByteArray::number(segment) + ',' + formatNumber(t) + ',' + formatNumber(p.x()) + ',' +
                      formatNumber(p.y());
            if (threeD)
                buffer += ',' + formatNumber(p.z());
            buffer += '\n';
            if (buffer.size() >= chunk && written)
                put();
        });
    }
    put();
    if (auto* file = qobject_cast<QFileDevice*>(&out))
        written = file->flush() && written;
    if (!written)
        return writeError(out);
    return std::nullopt;
}

}  // namespace curves::io
