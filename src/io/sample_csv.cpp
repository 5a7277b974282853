#include "io/sample_csv.h"

#include "engine/piecewise_curve.h"
#include "io/project_reader.h"
#include "io/chunked_text.h"

#include <QCoreApplication>
#include <QFileDevice>

#include <charconv>
#include <string>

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
    bool written = true;  // every write checked: a full disk must not pass for a short CSV
    ChunkedText text([&](std::string_view chunk) {
        written = out.write(chunk.data(), qint64(chunk.size())) == qint64(chunk.size());
        return written;
    });
    text.append(threeD ? "curve,segment,t,x,y,z\n" : "curve,segment,t,x,y\n");
    for (std::size_t i = 0; i < project.curves.size() && !text.failed(); ++i) {
        const engine::BuildResult built = engine::PiecewiseCurve::build(project.curves[i].spec);
        const auto& curve = std::get<engine::PiecewiseCurve>(built);
        const std::string prefix = std::to_string(i) + ',';
        curve.forEachSample(perSegment, [&](int segment, double t, const engine::Vec3& p) {
            char index[16];
            text.append(prefix);
            text.append(std::string_view(index, std::size_t(std::to_chars(index, index + sizeof index, segment).ptr - index)));
            text.append(',');
            text.number(t);
            text.append(',');
            text.number(p.x());
            text.append(',');
            text.number(p.y());
            if (threeD) {
                text.append(',');
                text.number(p.z());
            }
            text.append('\n');
        });
    }
    text.flush();
    written = !text.failed();
    if (auto* file = qobject_cast<QFileDevice*>(&out))
        written = file->flush() && written;
    if (!written)
        return writeError(out);
    return std::nullopt;
}

}  // namespace curves::io
