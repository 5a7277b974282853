// libFuzzer target for the DXF importer (dxflib underneath): any bytes either are refused with a
// message, or give curves that are finite, solvable and save and load back equal, with every
// note naming what it is about (docs/fuzzing.md).

#include "imported_checks.h"
#include "io/dxf_reader.h"

#include <cstdint>

using namespace curves;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const QByteArray dxf = QByteArray::fromRawData(reinterpret_cast<const char*>(data), qsizetype(size));
    io::DxfReadOptions options;
    options.pointLimit = 200'000;  // each run fast: the limits themselves are tested by tst_dxf_import
    options.entityLimit = 20'000;
    auto read = io::readDxf(dxf, QStringLiteral("fuzz.dxf"), options);
    if (const auto* e = std::get_if<io::Error>(&read)) {
        if (e->message.isEmpty())
            fuzz::fail("fuzz_dxf_reader", "a refusal without a message");
        return 0;
    }
    const io::ImportedDrawing& d = std::get<io::ImportedDrawing>(read);
    for (const io::ImportNote& n : d.notes)
        if (n.message.isEmpty())
            fuzz::fail("fuzz_dxf_reader", "a note without a message at", n.location);
    fuzz::checkImportedCurves("fuzz_dxf_reader", d.curves, true);
    return 0;
}
