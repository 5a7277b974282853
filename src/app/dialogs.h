#pragma once
// Small dialogs of the Help menu.

class QMainWindow;
class QWidget;

namespace curves::app {

void showAbout(QWidget* parent);
void showShortcuts(QMainWindow* window);
void showFileFormat(QWidget* parent);

}  // namespace curves::app
