#include "app/export_dialog.h"

#include "io/exporter.h"
#include "ui_export_dialog.h"

#include <QButtonGroup>
#include <QFileDialog>
#include <QFileInfo>
#include <QPushButton>
#include <QSettings>

namespace curves::app {

namespace {
using io::ExportFormat;
}  // namespace

ExportDialog::ExportDialog(const model::Document& document, model::CurveId current, const QString& suggestedPath,
                           engine::StandardView view, QWidget* parent)
    : QDialog(parent), m_document(document), m_current(current), m_ui(std::make_unique<Ui::ExportDialog>())
{
    m_ui->setupUi(this);
    setObjectName(QStringLiteral("exportDialog"));
    Ui::ExportDialog& ui = *m_ui;
    ui.format->addItem(tr("SVG — vector, true size (Inkscape, browsers, laser cutters)"), int(ExportFormat::Svg));
    ui.format->addItem(tr("PDF — vector, on a page"), int(ExportFormat::Pdf));
    ui.format->addItem(tr("PNG — image"), int(ExportFormat::Png));
    ui.format->addItem(tr("DXF — splines for CAD (LibreCAD, QCAD, AutoCAD)"), int(ExportFormat::Dxf));
    m_which = new QButtonGroup(this);
    m_which->addButton(ui.visibleCurves, int(io::ExportOptions::Curves::Visible));
    m_which->addButton(ui.allCurves, int(io::ExportOptions::Curves::All));
    m_which->addButton(ui.currentCurve, int(io::ExportOptions::Curves::Selected));
    ui.page->addItem(tr("The drawing's size"), int(io::ExportOptions::Page::Drawing));
    ui.page->addItem(QStringLiteral("A4"), int(io::ExportOptions::Page::A4));
    ui.page->addItem(QStringLiteral("A3"), int(io::ExportOptions::Page::A3));
    ui.page->addItem(QStringLiteral("Letter"), int(io::ExportOptions::Page::Letter));
    ui.dxfCurves->addItem(tr("One SPLINE per piece (exact in every CAD program)"), int(io::ExportOptions::DxfCurves::SplinePerPiece));
    ui.dxfCurves->addItem(tr("One SPLINE per curve"), int(io::ExportOptions::DxfCurves::SplinePerCurve));
    ui.dxfCurves->addItem(tr("A polyline within the tolerance (for CAM)"), int(io::ExportOptions::DxfCurves::Polyline));
    connect(ui.dxfCurves, &QComboBox::currentIndexChanged, this, [this] {
        m_ui->dxfTolerance->setEnabled(io::ExportOptions::DxfCurves(m_ui->dxfCurves->currentData().toInt()) ==
                                       io::ExportOptions::DxfCurves::Polyline);
    });
    for (engine::StandardView v : engine::allStandardViews)
        ui.view->addItem(io::viewDisplayName(v), int(v));
    ui.view->setCurrentIndex(ui.view->findData(int(view)));
    ui.buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    restoreChoices(suggestedPath);

    connect(ui.browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(ui.buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(ui.buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
    connect(ui.format, &QComboBox::activated, this, [this] {
        const QFileInfo f(m_ui->exportPath->text());
        const QString suffix = io::formatSuffix(ExportFormat(m_ui->format->currentData().toInt()));
        m_ui->exportPath->setText(f.path() + QLatin1Char('/') + f.completeBaseName() + QLatin1Char('.') + suffix);
        formatChanged();
    });
    connect(ui.exportPath, &QLineEdit::textEdited, this, [this](const QString& p) {
        if (const auto f = io::exportFormatFor(p))
            m_ui->format->setCurrentIndex(m_ui->format->findData(int(*f)));
        formatChanged();
    });
    connect(m_which, &QButtonGroup::idClicked, this, &ExportDialog::updateNotes);
    connect(ui.controlPoints, &QCheckBox::toggled, this, &ExportDialog::updateNotes);
    connect(ui.view, &QComboBox::activated, this, &ExportDialog::updateNotes);
    formatChanged();
}

ExportDialog::~ExportDialog() = default;

void ExportDialog::restoreChoices(const QString& suggestedPath)
{
    Ui::ExportDialog& ui = *m_ui;
    QSettings s;
    if (QAbstractButton* b = m_which->button(s.value(QStringLiteral("export/curves"), int(io::ExportOptions::Curves::Visible)).toInt()))
        b->setChecked(true);
    else
        ui.visibleCurves->setChecked(true);
    ui.controlPoints->setChecked(s.value(QStringLiteral("export/controlPoints"), false).toBool());
    ui.page->setCurrentIndex(std::max(0, ui.page->findData(s.value(QStringLiteral("export/page"), 0))));
    ui.landscape->setChecked(s.value(QStringLiteral("export/landscape"), false).toBool());
    ui.fit->setChecked(s.value(QStringLiteral("export/fit"), false).toBool());
    ui.margin->setValue(s.value(QStringLiteral("export/margin"), 10.0).toDouble());
    ui.dpi->setValue(s.value(QStringLiteral("export/dpi"), 300.0).toDouble());
    ui.pixelWidth->setValue(s.value(QStringLiteral("export/width"), 0).toInt());
    ui.transparent->setChecked(s.value(QStringLiteral("export/transparent"), false).toBool());
    ui.dxfCurves->setCurrentIndex(std::max(0, ui.dxfCurves->findData(s.value(QStringLiteral("export/dxfCurves"), 0))));
    ui.dxfTolerance->setValue(s.value(QStringLiteral("export/dxfTolerance"), 0.01).toDouble());
    ui.dxfTolerance->setEnabled(io::ExportOptions::DxfCurves(ui.dxfCurves->currentData().toInt()) == io::ExportOptions::DxfCurves::Polyline);
    const QString format = s.value(QStringLiteral("export/format"), QStringLiteral("svg")).toString();
    setPath(QFileInfo(suggestedPath).path() + QLatin1Char('/') + QFileInfo(suggestedPath).completeBaseName() +
            QLatin1Char('.') + format);
}

QString ExportDialog::path() const
{
    return m_ui->exportPath->text();
}

void ExportDialog::setPath(const QString& path)
{
    m_ui->exportPath->setText(path);
    if (const auto f = io::exportFormatFor(path))
        m_ui->format->setCurrentIndex(m_ui->format->findData(int(*f)));
    formatChanged();
}

io::ExportOptions ExportDialog::options() const
{
    const Ui::ExportDialog& ui = *m_ui;
    io::ExportOptions o;
    o.curves = io::ExportOptions::Curves(m_which->checkedId());
    if (m_current.isValid())
        o.selected = {m_current};
    o.controlPoints = ui.controlPoints->isChecked();
    o.page = io::ExportOptions::Page(ui.page->currentData().toInt());
    o.landscape = ui.landscape->isChecked();
    o.fitToPage = ui.fit->isChecked();
    o.marginMm = ui.margin->value();
    o.dpi = ui.dpi->value();
    o.pixelWidth = ui.pixelWidth->value();
    o.transparent = ui.transparent->isChecked();
    o.dxfCurves = io::ExportOptions::DxfCurves(ui.dxfCurves->currentData().toInt());
    o.dxfToleranceMm = ui.dxfTolerance->value();
    if (ExportFormat(ui.format->currentData().toInt()) != ExportFormat::Dxf)
        o.view = engine::StandardView(ui.view->currentData().toInt());
    return o;
}

void ExportDialog::browse()
{
    const auto format = ExportFormat(m_ui->format->currentData().toInt());
    const QString suffix = io::formatSuffix(format);
    const QString chosen = QFileDialog::getSaveFileName(this, tr("Export To"), m_ui->exportPath->text(),
                                                        tr("%1 files (*.%2)").arg(suffix.toUpper(), suffix));
    if (!chosen.isEmpty())
        setPath(QFileInfo(chosen).suffix().isEmpty() ? chosen + QLatin1Char('.') + suffix : chosen);
}

void ExportDialog::formatChanged()
{
    const auto format = ExportFormat(m_ui->format->currentData().toInt());
    m_ui->pdf->setVisible(format == ExportFormat::Pdf);
    m_ui->png->setVisible(format == ExportFormat::Png);
    m_ui->dxf->setVisible(format == ExportFormat::Dxf);
    m_ui->view->setEnabled(format != ExportFormat::Dxf);  // DXF: the true 3-D splines
    updateNotes();
    adjustSize();
}

void ExportDialog::updateNotes()
{
    const io::Drawing d = io::collectDrawing(m_document.project(), options());
    QStringList notes = d.notes;
    if (d.empty())
        notes << tr("Nothing would be drawn: no curve is included.");
    m_ui->notes->setText(notes.join(QLatin1Char('\n')));
    m_ui->notes->setVisible(!notes.isEmpty());
}

void ExportDialog::accept()
{
    const Ui::ExportDialog& ui = *m_ui;
    if (ui.exportPath->text().trimmed().isEmpty() || !io::exportFormatFor(ui.exportPath->text()))
        return;  // the file needs a name ending .svg, .pdf, .png or .dxf
    QSettings s;
    s.setValue(QStringLiteral("export/format"), io::formatSuffix(ExportFormat(ui.format->currentData().toInt())));
    s.setValue(QStringLiteral("export/curves"), m_which->checkedId());
    s.setValue(QStringLiteral("export/controlPoints"), ui.controlPoints->isChecked());
    s.setValue(QStringLiteral("export/page"), ui.page->currentData());
    s.setValue(QStringLiteral("export/landscape"), ui.landscape->isChecked());
    s.setValue(QStringLiteral("export/fit"), ui.fit->isChecked());
    s.setValue(QStringLiteral("export/margin"), ui.margin->value());
    s.setValue(QStringLiteral("export/dpi"), ui.dpi->value());
    s.setValue(QStringLiteral("export/width"), ui.pixelWidth->value());
    s.setValue(QStringLiteral("export/transparent"), ui.transparent->isChecked());
    s.setValue(QStringLiteral("export/dxfCurves"), ui.dxfCurves->currentData());
    s.setValue(QStringLiteral("export/dxfTolerance"), ui.dxfTolerance->value());
    QDialog::accept();
}

}  // namespace curves::app
