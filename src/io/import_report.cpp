#include "io/import_report.h"

#include "io/project_reader.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

namespace curves::io {

std::optional<Error> keepWithinProjectLimits(ImportedDrawing& imported, const QString& source)
{
    const auto tr = [](const char* text) { return QCoreApplication::translate("ImportLimits", text); };
    if (qsizetype(imported.curves.size()) > maxCurves)
        return Error{source, {}, tr("%L1 curves are more than the %L2 a drawing may have").arg(imported.curves.size()).arg(maxCurves)};
    int wide = 0, long_ = 0;
    for (model::CurveData& c : imported.curves) {
        if (c.style.width > maxStrokeWidth) {
            c.style.width = maxStrokeWidth;
            ++wide;
        }
        if (c.name.size() > maxNameLength) {
            qsizetype cut = maxNameLength;
            if (c.name[cut - 1].isHighSurrogate())
                --cut;  // never half a character
            c.name.truncate(cut);
            ++long_;
        }
    }
    if (wide > 0)
        imported.notes.push_back({ImportNote::Kind::Skipped, {},
                                  tr("stroke widths over %1 %2 are drawn %1 wide (curves: %3)")
                                      .arg(maxStrokeWidth).arg(model::unitsName(imported.units)).arg(wide)});
    if (long_ > 0)
        imported.notes.push_back({ImportNote::Kind::Skipped, {},
                                  tr("names longer than %1 characters are cut to that length (curves: %2)").arg(maxNameLength).arg(long_)});
    return std::nullopt;
}

std::variant<QByteArray, Error> importedBytes(const QString& path, qint64 limit, const QString& kind)
{
    const auto tr = [](const char* text) { return QCoreApplication::translate("ImportLimits", text); };
    const QString source = QFileInfo(path).fileName();
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error{source, {}, tr("cannot open: %1").arg(file.errorString())};
    if (file.size() > limit)
        return Error{source, {}, tr("%L1 bytes is over the limit of %L2 bytes for %3").arg(file.size()).arg(limit).arg(kind)};
    return file.readAll();
}

}  // namespace curves::io
