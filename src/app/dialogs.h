#pragma once
// Small dialogs of the Help and Edit menus.

class QMainWindow;
class QWidget;

namespace curves::app {

void showPreferences(QWidget* parent);
void showAbout(QWidget* parent);
void showShortcuts(QMainWindow* window);
void showFileFormat(QWidget* parent);

}  // namespace curves::app
