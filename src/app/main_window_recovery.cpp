// MainWindow: recovering autosaved drawings after a crash or a kill (see app/autosaver.h).

#include "app/main_window.h"

#include "app/autosaver.h"
#include "app/project_loading.h"
#include "app/recovery_dialog.h"
#include "io/project_file.h"
#include "io/recovery_store.h"

#include <QFileInfo>
#include <QLocale>
#include <QMessageBox>
#include <QStatusBar>

namespace curves::app {

void MainWindow::offerRecovery(bool sayIfNone)
{
    const QString store = io::defaultRecoveryStore();
    std::vector<io::RecoveryEntry> entries = io::recoverableEntries(store);
    if (entries.empty()) {
        if (sayIfNone)
            QMessageBox::information(this, tr("Recover Drawings"), tr("No autosaved drawings are waiting to be recovered."));
        return;
    }
    RecoveryDialog dialog(std::move(entries), this);
    dialog.exec();
    const std::vector<io::RecoveryEntry> chosen = dialog.chosenEntries();
    switch (dialog.choice()) {
    case RecoveryDialog::Choice::Later: return;
    case RecoveryDialog::Choice::Discard:
        for (const io::RecoveryEntry& e : chosen)
            io::discardEntry(store, e.id);
        statusBar()->showMessage(tr("Discarded %1 autosaved drawing(s)").arg(chosen.size()), 4000);
        return;
    case RecoveryDialog::Choice::Recover:
        for (const io::RecoveryEntry& e : chosen) {
            MainWindow* target = this;
            if (!isEmptyUntitled()) {  // this window has a drawing: each recovered one gets its own
                target = new MainWindow;
                target->setAttribute(Qt::WA_DeleteOnClose);
                target->show();
            }
            if (!target->recover(e) && target != this)
                target->close();
        }
        return;
    }
}

bool MainWindow::recover(const io::RecoveryEntry& entry)
{
    const QString store = io::defaultRecoveryStore();
    auto slot = io::RecoverySlot::claim(store, entry.id);
    if (!slot) {
        QMessageBox::warning(this, tr("Cannot recover %1").arg(entry.displayName()),
                             tr("Another Curve Designer window has taken this drawing; look for it there."));
        return false;
    }
    auto loaded = loadWithProgress(this, slot->documentFile(), entry.displayName());
    if (!loaded)
        return false;  // cancelled: the entry stays for later
    if (const auto* e = std::get_if<io::Error>(&*loaded)) {
        QMessageBox::warning(this, tr("Cannot recover %1").arg(entry.displayName()),
                             tr("%1\n\nThe autosaved copy is kept in %2.").arg(e->text(), QFileInfo(slot->documentFile()).absolutePath()));
        return false;
    }
    auto& project = std::get<io::LoadedProject>(*loaded);
    m_untitledName = entry.info.untitledName;
    adopt(std::move(project.project), entry.info.originalPath, project.warnings);
    m_document.undoStack().resetClean();  // modified: the changes are not in the file yet
    m_autosaver->adopt(std::move(slot));  // and recoverable until saved
    updateTitle();
    updateFileActions();
    statusBar()->showMessage(tr("Recovered %1 as autosaved %2: save it to keep the changes")
                                 .arg(entry.displayName(), QLocale().toString(entry.savedAt, QLocale::ShortFormat)),
                             10000);
    return true;
}

}  // namespace curves::app
