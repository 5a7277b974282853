#pragma once
// Edit > Preferences (its form is ui/preferences_dialog.ui), kept in QSettings: the units of new
// drawings ("new/units": mm, in or px), the autosave interval ("files/autosaveSeconds", 0: off)
// whether a save keeps a .bak of the previous version ("files/backup") and the grid step
// ("view/gridStep", in the drawing's units; 0: automatic).

#include <QDialog>

#include <memory>

namespace Ui {
class PreferencesDialog;
}

namespace curves::app {

[[nodiscard]] double gridStepSetting();  // 0: the grid adapts to the zoom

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
