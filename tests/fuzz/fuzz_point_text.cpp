// libFuzzer target for the points importer: any text, read with the layout and columns it is
// detected to have, gives curves of finite points that save and load back equal, and every line
// that gives no point is listed with its number and a reason (docs/fuzzing.md).

#include "imported_checks.h"
#include "io/point_text.h"

#include <cstdint>

using namespace curves;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QString text = QString::fromUtf8(reinterpret_cast<const char*>(data), qsizetype(size));
    const io::TextLayout layout = io::detectLayout(text);
    const io::TextTable table = io::splitTable(text, layout);
    const io::TextColumns columns = io::detectColumns(table);
    const io::ImportedPoints points = io::pointsFromTable(table, columns, layout, 200'000);
    qint64 count = 0;
    for (const io::ImportedPoints::Curve& c : points.curves) {
        if (c.points.empty())
            fuzz::fail("fuzz_point_text", "an imported curve without points:", c.name);
        count += qint64(c.points.size());
    }
    if (count != points.pointCount)
        fuzz::fail("fuzz_point_text", "the point count does not match the points");
    for (const io::ImportedPoints::Skipped& s : points.skipped)
        if (s.line < 1 || s.why.isEmpty())
            fuzz::fail("fuzz_point_text", "a skipped line without its number or reason");
    fuzz::checkImportedCurves("fuzz_point_text", io::curvesFromPoints(points, engine::CurveKind::CatmullRom), false);
    return 0;
}
