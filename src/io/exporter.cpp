#include "io/exporter.h"

#include "io/dxf_writer.h"
#include "io/painted_drawing.h"
#include "io/pdf_writer.h"
#include "io/project_file.h"
#include "io/svg_writer.h"

#include <QCoreApplication>
#include <QFile>
#include <QFileInfo>

#include <sys/stat.h>

namespace curves::io {

std::optional<ExportFormat> exportFormatFor(const QString& path)
{
    const QString suffix = QFileInfo(path).suffix().toLower();
    for (ExportFormat f : {ExportFormat::Svg, ExportFormat::Pdf, ExportFormat::Png, ExportFormat::Dxf})
        if (suffix == formatSuffix(f))
            return f;
    return std::nullopt;
}

QString formatSuffix(ExportFormat format)
{
    switch (format) {
    case ExportFormat::Svg: return QStringLiteral("svg");
    case ExportFormat::Pdf: return QStringLiteral("pdf");
    case ExportFormat::Png: return QStringLiteral("png");
    case ExportFormat::Dxf: return QStringLiteral("dxf");
    }
    return {};
}

bool needsGui(ExportFormat format)
{
    return format == ExportFormat::Png;  // PDF is written by io/pdf_writer, not painted
}

std::variant<QByteArray, Error> exportBytes(const Drawing& drawing, ExportFormat format, const ExportOptions& options,
                                            const QString& target)
{
    switch (format) {
    case ExportFormat::Svg: return svgDocument(drawing);
    case ExportFormat::Dxf: return dxfDocument(drawing, options);
    case ExportFormat::Pdf: return pdfDocument(drawing, options, target);
    case ExportFormat::Png: return pngImage(drawing, options, target);
    }
    return Error{target, QString(), QStringLiteral("unknown format")};
}

bool isSameFile(const QString& a, const QString& b)
{
    struct stat sa {}, sb {};
    return !a.isEmpty() && !b.isEmpty() && ::stat(QFile::encodeName(a).constData(), &sa) == 0 &&
           ::stat(QFile::encodeName(b).constData(), &sb) == 0 && sa.st_dev == sb.st_dev && sa.st_ino == sb.st_ino;
}

namespace {

struct Prepared {
    Drawing drawing;
    ExportFormat format;
    ExportOptions options;
};

// The drawing to export to `target`, its format and options, or why there is none.
std::variant<Prepared, Error> prepare(const model::Project& project, const QString& target, const ExportOptions& options,
                                      const QString& source)
{
    if (isSameFile(target, source))
        return Error{target, QString(),
                     QCoreApplication::translate("Exporter", "is the project being exported; choose another name for the export")};
    const auto format = exportFormatFor(target);
    if (!format)
        return Error{target, QString(),
                     QCoreApplication::translate("Exporter", "cannot export to \"%1\" files; supported: .svg, .pdf, .png, .dxf")
                         .arg(QFileInfo(target).suffix())};
    ExportOptions chosen = options;
    if (*format == ExportFormat::Dxf)
        chosen.view = engine::StandardView::Top;  // DXF keeps the true 3-D splines, seen from any side in CAD
    return Prepared{collectDrawing(project, chosen), *format, chosen};
}

}  // namespace

std::variant<QByteArray, Error> exportedBytes(const model::Project& project, const QString& target, const ExportOptions& options,
                                              const QString& source)
{
    auto prepared = prepare(project, target, options, source);
    if (const auto* e = std::get_if<Error>(&prepared))
        return *e;
    const Prepared& p = std::get<Prepared>(prepared);
    return exportBytes(p.drawing, p.format, p.options, target);
}

std::optional<Error> exportDrawing(const model::Project& project, const QString& target, const ExportOptions& options,
                                   const QString& source)
{
    auto prepared = prepare(project, target, options, source);
    if (const auto* e = std::get_if<Error>(&prepared))
        return *e;
    const Prepared& p = std::get<Prepared>(prepared);
    // SVG, DXF and PDF stream to the file: never a second copy of a large drawing in memory
    if (p.format == ExportFormat::Svg)
        return writeFileAtomically(target, [&p](ChunkedText& out) { writeSvg(p.drawing, out); });
    if (p.format == ExportFormat::Dxf)
        return writeFileAtomically(target, [&p](ChunkedText& out) { writeDxf(p.drawing, p.options, out); });
    if (p.format == ExportFormat::Pdf) {
        const auto page = pdfPage(p.drawing, p.options, target);
        if (const auto* e = std::get_if<Error>(&page))
            return *e;
        return writeFileAtomically(target, [&](ChunkedText& out) { writePdf(p.drawing, std::get<PdfPage>(page), out); });
    }
    auto bytes = exportBytes(p.drawing, p.format, p.options, target);
    if (const auto* e = std::get_if<Error>(&bytes))
        return *e;
    return writeFileAtomically(target, std::get<QByteArray>(bytes));
}

}  // namespace curves::io
