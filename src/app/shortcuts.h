#pragma once
// Where the window's keyboard shortcuts come from. The platform's standard keys (New, Save As,
// Undo, ...) are set here, with the common key where a platform defines none (the generic X11
// theme has no Save As key, for one); the program's own keys (F, G, A, ...) are in
// ui/main_window.ui. Tooltips are made from an action's text and its keys, never written by hand.

#include <QKeySequence>
#include <QList>

class QAction;

namespace curves::app {

// The platform's keys for `key`, or `fallback` where it has none.
[[nodiscard]] QList<QKeySequence> standardKeys(QKeySequence::StandardKey key, const QKeySequence& fallback);

// "Save As (Ctrl+Shift+S)": kept up to date when the action's text or keys change.
void nameShortcutInToolTip(QAction* action);

}  // namespace curves::app
