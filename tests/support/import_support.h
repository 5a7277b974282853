#pragma once
// Helpers shared by the importer tests: a curve by name, a note by what it says.

#include "io/import_report.h"

namespace curves::test {

inline const model::CurveData* named(const io::ImportedDrawing& d, const QString& name)
{
    for (const model::CurveData& c : d.curves)
        if (c.name == name)
            return &c;
    return nullptr;
}

inline const io::ImportNote* noteContaining(const io::ImportedDrawing& d, const QString& text)
{
    for (const io::ImportNote& n : d.notes)
        if (n.text().contains(text))
            return &n;
    return nullptr;
}

}  // namespace curves::test
