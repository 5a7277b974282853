#include "app/preferences_dialog.h"

#include "app/autosaver.h"
#include "ui_preferences_dialog.h"

#include <QSettings>

#include <cmath>

namespace curves::app {

double gridStepSetting()
{
    const double step = QSettings().value(QStringLiteral("view/gridStep"), 0.0).toDouble();
    return std::isfinite(step) && step > 0.0 ? step : 0.0;
}

PreferencesDialog::PreferencesDialog(QWidget* parent) : QDialog(parent), m_ui(std::make_unique<Ui::PreferencesDialog>())
{
    m_ui->setupUi(this);
    setObjectName(QStringLiteral("preferencesDialog"));
    m_ui->units->addItem(tr("Millimetres (mm)"), QStringLiteral("mm"));
    m_ui->units->addItem(tr("Inches (in)"), QStringLiteral("in"));
    m_ui->units->addItem(tr("Pixels (px, 1/96 in)"), QStringLiteral("px"));
    const QSettings settings;
    m_ui->units->setCurrentIndex(std::max(0, m_ui->units->findData(settings.value(QStringLiteral("new/units"), QStringLiteral("mm")))));
    m_ui->autosaveSeconds->setValue(autosaveSecondsSetting());
    m_ui->backup->setChecked(backupOnSaveSetting());
    m_ui->gridStep->setValue(gridStepSetting());
    connect(m_ui->buttons, &QDialogButtonBox::accepted, this, &PreferencesDialog::accept);
    connect(m_ui->buttons, &QDialogButtonBox::rejected, this, &PreferencesDialog::reject);
}

PreferencesDialog::~PreferencesDialog() = default;

void PreferencesDialog::accept()
{
    QSettings settings;
    settings.setValue(QStringLiteral("new/units"), m_ui->units->currentData());
    settings.setValue(QStringLiteral("files/autosaveSeconds"), m_ui->autosaveSeconds->value());
    settings.setValue(QStringLiteral("files/backup"), m_ui->backup->isChecked());
    settings.setValue(QStringLiteral("view/gridStep"), m_ui->gridStep->value());
    QDialog::accept();
}

}  // namespace curves::app
