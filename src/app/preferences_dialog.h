#pragma once
// Edit > Preferences (its form is ui/preferences_dialog.ui): the units of new drawings, kept in
// QSettings ("new/units": mm, in or px).

#include <QDialog>

#include <memory>

namespace Ui {
class PreferencesDialog;
}

namespace curves::app {

class PreferencesDialog final : public QDialog {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(PreferencesDialog)

public:
    explicit PreferencesDialog(QWidget* parent = nullptr);
    ~PreferencesDialog() override;

    void accept() override;  // stores the choices

private:
    std::unique_ptr<Ui::PreferencesDialog> m_ui;
};

}  // namespace curves::app
