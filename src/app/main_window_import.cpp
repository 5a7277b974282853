// File ▸ Import: points from text, paths and shapes from SVG, entities from DXF, each added as one undo step.
#include "app/main_window.h"

#include "app/fit_dialog.h"
#include "app/import_points_dialog.h"
#include "app/import_report_dialog.h"
#include "io/dxf_reader.h"
#include "io/svg_reader.h"
#include "model/selection.h"
#include "view/curve_view.h"
#include "view/view_area.h"

#include <QDir>
#include <QFileDialog>
#include <QFileInfo>
#include <QMessageBox>
#include <QSettings>
#include <QStatusBar>

#include <algorithm>

namespace curves::app {

namespace {

// An open dialog for an import, in the directory of the last file opened or imported.
QString importFileName(QWidget* parent, const QString& title, const QString& filter)
{
    QSettings settings;
    const QString dir = settings.value(QStringLiteral("files/lastDirectory"), QDir::homePath()).toString();
    const QString path = QFileDialog::getOpenFileName(parent, title, dir, filter);
    if (!path.isEmpty())
        settings.setValue(QStringLiteral("files/lastDirectory"), QFileInfo(path).absolutePath());
    return path;
}

}  // namespace

void MainWindow::addImportedCurves(std::vector<model::CurveData> curves, const QString& fileName)
{
    const std::size_t count = curves.size();
    const std::vector<model::CurveId> ids = m_editor.addCurves(std::move(curves), tr("Import %1 curves from %2").arg(count).arg(fileName));
    m_selection->setCurrentCurve(ids.front());
    m_area->forEachCanvas([](view::CurveView& canvas) { canvas.zoomToFit(); });
}

void MainWindow::importPointsDialog()
{
    const QString path = importFileName(this, tr("Import Points"), tr("Points (*.csv *.tsv *.txt *.xyz *.dat);;All files (*)"));
    if (path.isEmpty())
        return;
    auto text = io::readPointsText(path);
    if (const auto* e = std::get_if<io::Error>(&text)) {
        QMessageBox::warning(this, tr("Import Points"), e->text());
        return;
    }
    ImportPointsDialog dialog(std::get<QString>(std::move(text)), QFileInfo(path).fileName(), m_document.project().units, this);
    if (dialog.exec() != QDialog::Accepted)
        return;
    std::vector<model::CurveData> curves = dialog.curves();
    if (curves.empty()) {
        statusBar()->showMessage(tr("%1 gave no points").arg(QFileInfo(path).fileName()), 6000);
        return;
    }
    const std::size_t count = curves.size();
    addImportedCurves(std::move(curves), QFileInfo(path).fileName());
    statusBar()->showMessage(tr("Imported %1 points in %2 curves from %3; %4 lines gave no point")
                                 .arg(dialog.points().pointCount).arg(count).arg(QFileInfo(path).fileName())
                                 .arg(std::count_if(dialog.points().skipped.begin(), dialog.points().skipped.end(),
                                                    [](const auto& s) { return !s.comment; })),
                             8000);
}

void MainWindow::importSvgDialog()
{
    importDrawingDialog(tr("Import SVG"), tr("SVG drawings (*.svg);;All files (*)"), [](const QString& path, model::Units units) {
        io::SvgReadOptions options;
        options.units = units;
        return io::importSvgFile(path, options);
    });
}

void MainWindow::importDxfDialog()
{
    importDrawingDialog(tr("Import DXF"), tr("DXF drawings (*.dxf);;All files (*)"), [](const QString& path, model::Units units) {
        io::DxfReadOptions options;
        options.units = units;
        return io::importDxfFile(path, options);
    });
}

void MainWindow::importDrawingDialog(const QString& title, const QString& filter,
                                     const std::function<std::variant<io::ImportedDrawing, io::Error>(const QString&, model::Units)>& read)
{
    const QString path = importFileName(this, title, filter);
    if (path.isEmpty())
        return;
    const QString fileName = QFileInfo(path).fileName();
    auto imported = read(path, m_document.project().units);  // true size in the drawing's units
    if (const auto* e = std::get_if<io::Error>(&imported)) {
        QMessageBox::warning(this, title, e->text());
        return;
    }
    io::ImportedDrawing& d = std::get<io::ImportedDrawing>(imported);
    if (reportNeedsReading(d) || d.curves.empty()) {
        ImportReportDialog report(d, fileName, this);
        if (report.exec() != QDialog::Accepted || d.curves.empty())
            return;
    }
    const std::size_t count = d.curves.size();
    addImportedCurves(std::move(d.curves), fileName);
    QString approximated;
    for (const io::ImportNote& n : d.notes)
        if (n.kind == io::ImportNote::Kind::Approximated)
            approximated += QStringLiteral("; ") + n.message;
    statusBar()->showMessage(tr("Imported %1 curves from %2").arg(count).arg(fileName) + approximated, 8000);
}

void MainWindow::fitDialog()
{
    const model::CurveId id = m_selection->currentCurve();
    const model::CurveData* curve = m_document.curve(id);
    if (!curve) {
        statusBar()->showMessage(tr("Fit: choose a curve first"), 4000);
        return;
    }
    if (curve->locked) {
        statusBar()->showMessage(tr("%1 is locked").arg(curve->name), 4000);
        return;
    }
    FitDialog dialog(*curve, model::unitsName(m_document.project().units), this);
    if (dialog.exec() != QDialog::Accepted || dialog.result().spec.points.empty())
        return;
    const engine::FitResult& fit = dialog.result();
    const std::size_t before = curve->spec.points.size();
    m_editor.replaceByFit(id, fit.spec, tr("Fit %1: %2 points to %3").arg(curve->name).arg(before).arg(fit.spec.points.size()));
    statusBar()->showMessage(tr("Fitted %1 control points, largest deviation %2").arg(fit.spec.points.size()).arg(fit.maxDeviation, 0, 'g', 4), 8000);
}

}  // namespace curves::app
