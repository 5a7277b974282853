#include "app/import_report_dialog.h"

#include <QDialogButtonBox>
#include <QLabel>
#include <QListWidget>
#include <QPushButton>
#include <QStyle>
#include <QVBoxLayout>

#include <algorithm>

namespace curves::app {

namespace {

QString kindLabel(io::ImportNote::Kind kind)
{
    switch (kind) {
    case io::ImportNote::Kind::Error: return ImportReportDialog::tr("Wrong");
    case io::ImportNote::Kind::Approximated: return ImportReportDialog::tr("Approximated");
    case io::ImportNote::Kind::Skipped: break;
    }
    return ImportReportDialog::tr("Left out");
}

}  // namespace

bool reportNeedsReading(const io::ImportedDrawing& imported)
{
    return std::any_of(imported.notes.begin(), imported.notes.end(),
                       [](const io::ImportNote& n) { return n.kind != io::ImportNote::Kind::Approximated; });
}

ImportReportDialog::ImportReportDialog(const io::ImportedDrawing& imported, const QString& fileName, QWidget* parent)
    : QDialog(parent)
{
    setObjectName(QStringLiteral("importReport"));
    setWindowTitle(tr("Import %1").arg(fileName));
    auto* layout = new QVBoxLayout(this);
    const auto errors = std::count_if(imported.notes.begin(), imported.notes.end(),
                                      [](const io::ImportNote& n) { return n.kind == io::ImportNote::Kind::Error; });
    QString text = tr("%1 gives %2 curves with %3 points.").arg(fileName.toHtmlEscaped()).arg(imported.curves.size()).arg(imported.pointCount);
    if (errors > 0)
        text += QLatin1Char(' ') + tr("Parts of it are wrong (%1 notes): they are drawn up to the error or left out.").arg(errors);
    text += QLatin1Char(' ') + (imported.curves.empty() ? tr("There is nothing to import.") : tr("Import the curves without what the notes name?"));
    auto* summary = new QLabel(text, this);
    summary->setObjectName(QStringLiteral("reportSummary"));
    summary->setWordWrap(true);
    layout->addWidget(summary);
    auto* notes = new QListWidget(this);
    notes->setObjectName(QStringLiteral("reportNotes"));
    notes->setWordWrap(true);
    notes->setAlternatingRowColors(true);
    for (const io::ImportNote& n : imported.notes) {
        auto* item = new QListWidgetItem(kindLabel(n.kind) + QStringLiteral(" — ") + n.text(), notes);
        if (n.kind == io::ImportNote::Kind::Error)
            item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxWarning));
        else
            item->setIcon(style()->standardIcon(QStyle::SP_MessageBoxInformation));
    }
    layout->addWidget(notes, 1);
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("&Import"));
    buttons->button(QDialogButtonBox::Ok)->setEnabled(!imported.curves.empty());
    connect(buttons, &QDialogButtonBox::accepted, this, &QDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &QDialog::reject);
    layout->addWidget(buttons);
    resize(640, 360);
}

}  // namespace curves::app
