#pragma once
// Helpers for tests that drive the window: real mouse events on the canvas, a drag in steps,
// answering a modal message box, and the window's bundled example files.

#include "app/main_window.h"
#include "view/curve_scene.h"
#include "view/curve_view.h"
#include "view/scene_coordinates.h"

#include <QAbstractButton>
#include <QAction>
#include <QApplication>
#include <QMessageBox>
#include <QMouseEvent>
#include <QTest>
#include <QTimer>

#include <functional>
#include <memory>

namespace curves::test {

inline const QString examplesDir = QStringLiteral(CURVES_SOURCE_DIR "/resources/examples/");

// The window's action of that object name (actionUndo), or null.
inline QAction* action(app::MainWindow& w, const char* name)
{
    return w.findChild<QAction*>(QLatin1String(name));
}

inline QPoint toViewport(app::MainWindow& w, const engine::Vec3& p)
{
    return w.canvas()->mapFromScene(w.scene()->projection().toScene(p));
}

inline void send(QWidget* target, QEvent::Type type, const QPoint& pos, Qt::MouseButton button,
                 Qt::MouseButtons buttons, Qt::KeyboardModifiers modifiers = Qt::NoModifier)
{
    QMouseEvent e(type, QPointF(pos), QPointF(target->mapToGlobal(pos)), button, buttons, modifiers);
    QApplication::sendEvent(target, &e);
}

// Press `button` at `from`, move in steps to `to` with it held, release (unless `release` is false).
inline void drag(QWidget* viewport, const QPoint& from, const QPoint& to, int steps = 10, bool release = true,
                 Qt::MouseButton button = Qt::LeftButton)
{
    send(viewport, QEvent::MouseButtonPress, from, button, button);
    for (int k = 1; k <= steps; ++k)
        send(viewport, QEvent::MouseMove, from + (to - from) * k / steps, Qt::NoButton, button);
    if (release)
        send(viewport, QEvent::MouseButtonRelease, to, button, Qt::NoButton);
}

// The main window as every window test starts: 1300 x 850, shown, exposed and active (null if
// not): the menus' shortcuts reach only an active window, and activation comes asynchronously.
inline std::unique_ptr<app::MainWindow> shownWindow()
{
    auto window = std::make_unique<app::MainWindow>();
    window->resize(1300, 850);
    window->show();
    window->activateWindow();
    return QTest::qWaitForWindowExposed(window.get(), 30000) && QTest::qWaitForWindowActive(window.get(), 30000) ? std::move(window)
                                                                                                        : nullptr;
}

// Opens a bundled example by file name and lets the fit after opening run from the event loop.
inline bool openExample(app::MainWindow& window, const QString& name)
{
    const bool opened = window.openFile(examplesDir + name);
    QTest::qWait(20);
    return opened;
}

// Closes a test's window without the save prompt.
inline void closeWindow(std::unique_ptr<app::MainWindow>& window)
{
    if (window)
        window->document().undoStack().setClean();
    window.reset();
}

// Runs `act` on the first modal widget for which `wanted` holds, looking every 10 ms from the event
// loop (for up to 20 s): the window may run its loop before a dialog appears (work in the
// background, a progress dialog), so the dialog is waited for, not assumed.
inline void whenModal(std::function<bool(QWidget*)> wanted, std::function<void(QWidget*)> act, int triesLeft = 2000)
{
    QTimer::singleShot(triesLeft == 2000 ? 0 : 10, [wanted = std::move(wanted), act = std::move(act), triesLeft]() mutable {
        QWidget* modal = QApplication::activeModalWidget();
        if (modal && wanted(modal))
            act(modal);
        else if (triesLeft > 0)
            whenModal(std::move(wanted), std::move(act), triesLeft - 1);
    });
}

// Answers the next modal message box with `button`, remembering its text.
inline void answerNextMessageBox(QMessageBox::StandardButton button, QString* text = nullptr)
{
    whenModal([](QWidget* w) { return qobject_cast<QMessageBox*>(w) != nullptr; },
              [button, text](QWidget* w) {
                  auto* box = static_cast<QMessageBox*>(w);
                  if (text)
                      *text = box->text();
                  box->button(button)->click();
              });
}

// Clicks the button named `buttonName` in the next modal dialog that has one (a custom button of a
// box or dialog).
inline void clickInNextModal(const QString& buttonName)
{
    whenModal([buttonName](QWidget* w) { return w->findChild<QAbstractButton*>(buttonName) != nullptr; },
              [buttonName](QWidget* w) { w->findChild<QAbstractButton*>(buttonName)->click(); });
}

}  // namespace curves::test
