#pragma once
// A printed project as a test reads it: printDrawing to an A4 PDF, rendered by pdftoppm at one
// pixel per millimetre, its text by pdftotext (poppler-utils, which .ci/install-deps installs),
// and the box of its ink above the footer.

#include "app/print_drawing.h"

#include <QImage>
#include <QPageSize>
#include <QPrinter>
#include <QProcess>
#include <QRect>
#include <QTemporaryDir>

namespace curves::test {

struct PrintedPage {
    QImage image;  // 1 px per mm; null if pdftoppm rendered nothing
    QString text;
    // The dark pixels' box, the footer's last 20 mm left out.
    [[nodiscard]] QRect inkAboveFooter() const
    {
        int left = image.width(), right = -1, top = image.height(), bottom = -1;
        for (int y = 0; y < image.height() - 20; ++y)
            for (int x = 0; x < image.width(); ++x)
                if (qGray(image.pixel(x, y)) < 128) {
                    left = std::min(left, x);
                    right = std::max(right, x);
                    top = std::min(top, y);
                    bottom = std::max(bottom, y);
                }
        return right < 0 ? QRect() : QRect(QPoint(left, top), QPoint(right, bottom));
    }
};

inline PrintedPage printed(const model::Project& project, const QString& fileName, const app::PrintOptions& options)
{
    QTemporaryDir dir;
    const QString pdf = dir.filePath(QStringLiteral("print.pdf"));
    {
        QPrinter printer(QPrinter::HighResolution);
        printer.setOutputFormat(QPrinter::PdfFormat);
        printer.setOutputFileName(pdf);
        printer.setPageSize(QPageSize(QPageSize::A4));
        app::printDrawing(printer, project, fileName, options);
    }
    QProcess render;
    render.start(QStringLiteral("pdftoppm"), {QStringLiteral("-png"), QStringLiteral("-r"), QStringLiteral("25.4"),
                                              QStringLiteral("-singlefile"), pdf, dir.filePath(QStringLiteral("print"))});
    render.waitForFinished(30000);
    QProcess text;
    text.start(QStringLiteral("pdftotext"), {pdf, QStringLiteral("-")});
    text.waitForFinished(30000);
    return {QImage(dir.filePath(QStringLiteral("print.png"))), QString::fromUtf8(text.readAllStandardOutput())};
}

}  // namespace curves::test
