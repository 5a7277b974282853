#pragma once
// Before an import adds its curves: what the file gave and the report of what it left out or
// had wrong, each with its place, so the user decides knowing what is missing (Import or Cancel).

#include "io/import_report.h"

#include <QDialog>

namespace curves::app {

class ImportReportDialog final : public QDialog {
    Q_OBJECT

public:
    ImportReportDialog(const io::ImportedDrawing& imported, const QString& fileName, QWidget* parent = nullptr);
};

// Whether the report says more than that arcs were approximated: then it is shown before importing.
[[nodiscard]] bool reportNeedsReading(const io::ImportedDrawing& imported);

}  // namespace curves::app
