#include "app/export_dialog.h"

#include "io/exporter.h"

#include <QButtonGroup>
#include <QCheckBox>
#include <QComboBox>
#include <QDialogButtonBox>
#include <QDoubleSpinBox>
#include <QFileDialog>
#include <QFileInfo>
#include <QFormLayout>
#include <QGroupBox>
#include <QHBoxLayout>
#include <QLabel>
#include <QLineEdit>
#include <QPushButton>
#include <QRadioButton>
#include <QSettings>
#include <QSpinBox>
#include <QVBoxLayout>

namespace curves::app {

namespace {
using io::ExportFormat;
constexpr ExportFormat formats[] = {ExportFormat::Svg, ExportFormat::Pdf, ExportFormat::Png, ExportFormat::Dxf};
}  // namespace

ExportDialog::ExportDialog(const model::Document& document, model::CurveId current, const QString& suggestedPath,
                           QWidget* parent)
    : QDialog(parent), m_document(document), m_current(current)
{
    setWindowTitle(tr("Export Drawing"));
    setObjectName(QStringLiteral("exportDialog"));
    m_path = new QLineEdit(this);
    m_path->setObjectName(QStringLiteral("exportPath"));
    auto* browse = new QPushButton(tr("Browse…"), this);
    m_format = new QComboBox(this);
    m_format->addItem(tr("SVG — vector, true size (Inkscape, browsers, laser cutters)"), int(ExportFormat::Svg));
    m_format->addItem(tr("PDF — vector, on a page"), int(ExportFormat::Pdf));
    m_format->addItem(tr("PNG — image"), int(ExportFormat::Png));
    m_format->addItem(tr("DXF — splines for CAD (LibreCAD, QCAD, AutoCAD)"), int(ExportFormat::Dxf));
    auto* which = new QHBoxLayout;
    m_which = new QButtonGroup(this);
    const std::pair<io::ExportOptions::Curves, QString> choices[] = {{io::ExportOptions::Curves::Visible, tr("Visible curves")},
                                                                     {io::ExportOptions::Curves::All, tr("All curves")},
                                                                     {io::ExportOptions::Curves::Selected, tr("The current curve")}};
    for (const auto& [value, text] : choices) {
        auto* b = new QRadioButton(text, this);
        m_which->addButton(b, int(value));
        which->addWidget(b);
    }
    m_controlPoints = new QCheckBox(tr("Draw the control points and polygons"), this);
    m_pdf = new QGroupBox(tr("Page (PDF)"), this);
    m_page = new QComboBox(m_pdf);
    m_page->addItem(tr("The drawing's size"), int(io::ExportOptions::Page::Drawing));
    m_page->addItem(QStringLiteral("A4"), int(io::ExportOptions::Page::A4));
    m_page->addItem(QStringLiteral("A3"), int(io::ExportOptions::Page::A3));
    m_page->addItem(QStringLiteral("Letter"), int(io::ExportOptions::Page::Letter));
    m_landscape = new QCheckBox(tr("Landscape"), m_pdf);
    m_fit = new QCheckBox(tr("Fit to page (otherwise 1:1)"), m_pdf);
    m_margin = new QDoubleSpinBox(m_pdf);
    m_margin->setRange(0, 100);
    m_margin->setSuffix(tr(" mm"));
    auto* pdfForm = new QFormLayout(m_pdf);
    pdfForm->addRow(tr("Page"), m_page);
    pdfForm->addRow(QString(), m_landscape);
    pdfForm->addRow(QString(), m_fit);
    pdfForm->addRow(tr("Margins"), m_margin);
    m_png = new QGroupBox(tr("Image (PNG)"), this);
    m_dpi = new QDoubleSpinBox(m_png);
    m_dpi->setRange(1, 10000);
    m_dpi->setSuffix(tr(" dpi"));
    m_width = new QSpinBox(m_png);
    m_width->setRange(0, 100000);
    m_width->setSpecialValueText(tr("from the resolution"));
    m_width->setSuffix(tr(" px"));
    m_transparent = new QCheckBox(tr("Transparent background"), m_png);
    auto* pngForm = new QFormLayout(m_png);
    pngForm->addRow(tr("Resolution"), m_dpi);
    pngForm->addRow(tr("Width"), m_width);
    pngForm->addRow(QString(), m_transparent);
    m_notes = new QLabel(this);
    m_notes->setWordWrap(true);
    m_notes->setStyleSheet(QStringLiteral("color: #8a6d00;"));
    auto* buttons = new QDialogButtonBox(QDialogButtonBox::Ok | QDialogButtonBox::Cancel, this);
    buttons->button(QDialogButtonBox::Ok)->setText(tr("Export"));
    auto* pathRow = new QHBoxLayout;
    pathRow->addWidget(m_path, 1);
    pathRow->addWidget(browse);
    auto* form = new QFormLayout;
    form->addRow(tr("File"), pathRow);
    form->addRow(tr("Format"), m_format);
    form->addRow(tr("Include"), which);
    form->addRow(QString(), m_controlPoints);
    auto* layout = new QVBoxLayout(this);
    layout->addLayout(form);
    layout->addWidget(m_pdf);
    layout->addWidget(m_png);
    layout->addWidget(m_notes);
    layout->addWidget(buttons);

    QSettings s;
    m_which->button(s.value(QStringLiteral("export/curves"), int(io::ExportOptions::Curves::Visible)).toInt())->setChecked(true);
    m_controlPoints->setChecked(s.value(QStringLiteral("export/controlPoints"), false).toBool());
    m_page->setCurrentIndex(std::max(0, m_page->findData(s.value(QStringLiteral("export/page"), 0))));
    m_landscape->setChecked(s.value(QStringLiteral("export/landscape"), false).toBool());
    m_fit->setChecked(s.value(QStringLiteral("export/fit"), false).toBool());
    m_margin->setValue(s.value(QStringLiteral("export/margin"), 10.0).toDouble());
    m_dpi->setValue(s.value(QStringLiteral("export/dpi"), 300.0).toDouble());
    m_width->setValue(s.value(QStringLiteral("export/width"), 0).toInt());
    m_transparent->setChecked(s.value(QStringLiteral("export/transparent"), false).toBool());
    const QString format = s.value(QStringLiteral("export/format"), QStringLiteral("svg")).toString();
    setPath(QFileInfo(suggestedPath).path() + QLatin1Char('/') + QFileInfo(suggestedPath).completeBaseName() +
            QLatin1Char('.') + format);

    connect(browse, &QPushButton::clicked, this, &ExportDialog::browse);
    connect(buttons, &QDialogButtonBox::accepted, this, &ExportDialog::accept);
    connect(buttons, &QDialogButtonBox::rejected, this, &ExportDialog::reject);
    connect(m_format, &QComboBox::activated, this, [this] {
        const QFileInfo f(m_path->text());
        const QString suffix = io::formatSuffix(ExportFormat(m_format->currentData().toInt()));
        m_path->setText(f.path() + QLatin1Char('/') + f.completeBaseName() + QLatin1Char('.') + suffix);
        formatChanged();
    });
    connect(m_path, &QLineEdit::textEdited, this, [this](const QString& p) {
        if (const auto f = io::exportFormatFor(p))
            m_format->setCurrentIndex(m_format->findData(int(*f)));
        formatChanged();
    });
    connect(m_which, &QButtonGroup::idClicked, this, &ExportDialog::updateNotes);
    connect(m_controlPoints, &QCheckBox::toggled, this, &ExportDialog::updateNotes);
    formatChanged();
}

QString ExportDialog::path() const
{
    return m_path->text();
}

void ExportDialog::setPath(const QString& path)
{
    m_path->setText(path);
    if (const auto f = io::exportFormatFor(path))
        m_format->setCurrentIndex(m_format->findData(int(*f)));
    formatChanged();
}

io::ExportOptions ExportDialog::options() const
{
    io::ExportOptions o;
    o.curves = io::ExportOptions::Curves(m_which->checkedId());
    if (m_current.isValid())
        o.selected = {m_current};
    o.controlPoints = m_controlPoints->isChecked();
    o.page = io::ExportOptions::Page(m_page->currentData().toInt());
    o.landscape = m_landscape->isChecked();
    o.fitToPage = m_fit->isChecked();
    o.marginMm = m_margin->value();
    o.dpi = m_dpi->value();
    o.pixelWidth = m_width->value();
    o.transparent = m_transparent->isChecked();
    return o;
}

void ExportDialog::browse()
{
    const auto format = ExportFormat(m_format->currentData().toInt());
    const QString suffix = io::formatSuffix(format);
    const QString chosen = QFileDialog::getSaveFileName(this, tr("Export To"), m_path->text(),
                                                        tr("%1 files (*.%2)").arg(suffix.toUpper(), suffix));
    if (!chosen.isEmpty())
        setPath(QFileInfo(chosen).suffix().isEmpty() ? chosen + QLatin1Char('.') + suffix : chosen);
}

void ExportDialog::formatChanged()
{
    const auto format = ExportFormat(m_format->currentData().toInt());
    m_pdf->setVisible(format == ExportFormat::Pdf);
    m_png->setVisible(format == ExportFormat::Png);
    updateNotes();
    adjustSize();
}

void ExportDialog::updateNotes()
{
    const io::Drawing d = io::collectDrawing(m_document.project(), options());
    QStringList notes = d.notes;
    if (d.empty())
        notes << tr("Nothing would be drawn: no curve is included.");
    m_notes->setText(notes.join(QLatin1Char('\n')));
    m_notes->setVisible(!notes.isEmpty());
}

void ExportDialog::accept()
{
    if (m_path->text().trimmed().isEmpty() || !io::exportFormatFor(m_path->text()))
        return;  // the file needs a name ending .svg, .pdf, .png or .dxf
    QSettings s;
    s.setValue(QStringLiteral("export/format"), io::formatSuffix(ExportFormat(m_format->currentData().toInt())));
    s.setValue(QStringLiteral("export/curves"), m_which->checkedId());
    s.setValue(QStringLiteral("export/controlPoints"), m_controlPoints->isChecked());
    s.setValue(QStringLiteral("export/page"), m_page->currentData());
    s.setValue(QStringLiteral("export/landscape"), m_landscape->isChecked());
    s.setValue(QStringLiteral("export/fit"), m_fit->isChecked());
    s.setValue(QStringLiteral("export/margin"), m_margin->value());
    s.setValue(QStringLiteral("export/dpi"), m_dpi->value());
    s.setValue(QStringLiteral("export/width"), m_width->value());
    s.setValue(QStringLiteral("export/transparent"), m_transparent->isChecked());
    QDialog::accept();
}

}  // namespace curves::app
