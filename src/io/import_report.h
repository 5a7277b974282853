#pragma once
// What an importer (SVG, DXF) made of a file: its curves and a report of everything it skipped,
// could not read or approximated, each with its place, so nothing is lost unsaid.

#include "io/io_error.h"
#include "model/project.h"

#include <QByteArray>
#include <QString>

#include <optional>
#include <variant>
#include <vector>

namespace curves::io {

struct ImportNote {
    enum class Kind {
        Skipped,       // something the importer does not turn into curves (text, an image), or part of it (a colour)
        Error,         // the file is wrong here; the element is left out or drawn up to the error
        Approximated,  // curves that are close to the source, not exact (arcs as cubics)
    };
    Kind kind = Kind::Skipped;
    QString location;  // "line 12, <path id="leaf">", or empty for the whole file
    QString message;

    [[nodiscard]] QString text() const { return location.isEmpty() ? message : location + QStringLiteral(": ") + message; }
};

struct ImportedDrawing {
    QString title;
    model::Units units = model::Units::Millimetres;  // the coordinates' units
    std::vector<model::CurveData> curves;            // ids unset
    std::vector<ImportNote> notes;
    qint64 pointCount = 0;

    [[nodiscard]] const ImportNote* firstError() const
    {
        for (const ImportNote& n : notes)
            if (n.kind == ImportNote::Kind::Error)
                return &n;
        return nullptr;
    }
};

// What a project file can hold, kept by every importer: stroke widths over the loader's limit
// drawn at it and names cut to its length (each said in a note); more curves than a project may
// have is an error.
[[nodiscard]] std::optional<Error> keepWithinProjectLimits(ImportedDrawing& imported, const QString& source);

// The bytes of a file to import, refused when it cannot be opened or is over `limit` bytes
// ("... over the limit of N bytes for an SVG file", `kind` naming it). The error's source is the
// file's name.
[[nodiscard]] std::variant<QByteArray, Error> importedBytes(const QString& path, qint64 limit, const QString& kind);

}  // namespace curves::io
