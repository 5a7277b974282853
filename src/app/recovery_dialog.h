#pragma once
// The dialog the designer shows at start when autosaved drawings are waiting (form:
// ui/recovery_dialog.ui): each drawing's name, original file, age and size, ticked to recover;
// Recover, Discard (after a confirmation) or Later.

#include "io/recovery_store.h"

#include <QDialog>

#include <memory>
#include <vector>

namespace Ui {
class RecoveryDialog;
}

namespace curves::app {

class RecoveryDialog final : public QDialog {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(RecoveryDialog)

public:
    enum class Choice { Recover, Discard, Later };

    RecoveryDialog(std::vector<io::RecoveryEntry> entries, QWidget* parent = nullptr);
    ~RecoveryDialog() override;

    [[nodiscard]] Choice choice() const noexcept { return m_choice; }
    [[nodiscard]] std::vector<io::RecoveryEntry> chosenEntries() const;  // the ticked ones

    // "3 minutes ago", "2 days ago": how old an autosave is.
    [[nodiscard]] static QString age(const QDateTime& when, const QDateTime& now);

private:
    void finish(Choice choice);

    std::unique_ptr<Ui::RecoveryDialog> m_ui;
    std::vector<io::RecoveryEntry> m_entries;
    Choice m_choice = Choice::Later;
};

}  // namespace curves::app
