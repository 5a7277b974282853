#include "app/recovery_dialog.h"

#include "ui_recovery_dialog.h"

#include <QDir>
#include <QLocale>
#include <QMessageBox>
#include <QPushButton>

namespace curves::app {

RecoveryDialog::RecoveryDialog(std::vector<io::RecoveryEntry> entries, QWidget* parent)
    : QDialog(parent), m_ui(std::make_unique<Ui::RecoveryDialog>()), m_entries(std::move(entries))
{
    m_ui->setupUi(this);
    setObjectName(QStringLiteral("recoveryDialog"));
    const QDateTime now = QDateTime::currentDateTime();
    for (const io::RecoveryEntry& e : m_entries) {
        auto* item = new QTreeWidgetItem(m_ui->entries);
        item->setText(0, e.displayName());
        item->setText(1, e.info.originalPath.isEmpty() ? tr("never saved") : QDir::toNativeSeparators(e.info.originalPath));
        item->setText(2, age(e.savedAt, now));
        item->setToolTip(2, QLocale().toString(e.savedAt, QLocale::LongFormat));
        item->setText(3, QLocale().formattedDataSize(e.bytes));
        item->setCheckState(0, Qt::Checked);
    }
    for (int c = 0; c < m_ui->entries->columnCount(); ++c)
        m_ui->entries->resizeColumnToContents(c);
    QPushButton* recover = m_ui->buttons->addButton(tr("&Recover"), QDialogButtonBox::AcceptRole);
    recover->setObjectName(QStringLiteral("recoverButton"));
    recover->setDefault(true);
    QPushButton* discard = m_ui->buttons->addButton(tr("&Discard"), QDialogButtonBox::DestructiveRole);
    discard->setObjectName(QStringLiteral("discardButton"));
    QPushButton* later = m_ui->buttons->addButton(tr("&Later"), QDialogButtonBox::RejectRole);
    later->setObjectName(QStringLiteral("laterButton"));
    connect(recover, &QPushButton::clicked, this, [this] { finish(Choice::Recover); });
    connect(discard, &QPushButton::clicked, this, [this] {
        const auto n = chosenEntries().size();
        if (n == 0)
            return;
        QMessageBox box(QMessageBox::Warning, tr("Discard autosaved drawings"),
                        n == 1 ? tr("Delete the autosaved copy? Its unsaved changes cannot be recovered afterwards.")
                               : tr("Delete the autosaved copies of %1 drawings? Their unsaved changes cannot be recovered afterwards.").arg(n),
                        QMessageBox::Discard | QMessageBox::Cancel, this);
        box.setObjectName(QStringLiteral("confirmDiscardBox"));
        if (box.exec() == QMessageBox::Discard)
            finish(Choice::Discard);
    });
    connect(later, &QPushButton::clicked, this, [this] { finish(Choice::Later); });
    // Recover and Discard need something ticked
    auto update = [this, recover, discard] {
        const bool any = !chosenEntries().empty();
        recover->setEnabled(any);
        discard->setEnabled(any);
    };
    connect(m_ui->entries, &QTreeWidget::itemChanged, this, update);
    update();
}

RecoveryDialog::~RecoveryDialog() = default;

std::vector<io::RecoveryEntry> RecoveryDialog::chosenEntries() const
{
    std::vector<io::RecoveryEntry> chosen;
    for (int i = 0; i < m_ui->entries->topLevelItemCount(); ++i)
        if (m_ui->entries->topLevelItem(i)->checkState(0) == Qt::Checked)
            chosen.push_back(m_entries[std::size_t(i)]);
    return chosen;
}

QString RecoveryDialog::age(const QDateTime& when, const QDateTime& now)
{
    const qint64 s = std::max<qint64>(0, when.secsTo(now));
    if (s < 60)
        return tr("just now");
    // no translator is loaded, so no "%n minute(s)": say the plural ourselves
    auto ago = [](qint64 n, const char* one, const char* many) { return n == 1 ? tr(one) : tr(many).arg(n); };
    if (s < 3600)
        return ago(s / 60, "a minute ago", "%1 minutes ago");
    if (s < 86400)
        return ago(s / 3600, "an hour ago", "%1 hours ago");
    return ago(s / 86400, "a day ago", "%1 days ago");
}

void RecoveryDialog::finish(Choice choice)
{
    m_choice = choice;
    if (choice == Choice::Later)
        reject();
    else
        accept();
}

}  // namespace curves::app
