#include "app/shortcuts.h"

#include <QAction>

namespace curves::app {

QList<QKeySequence> standardKeys(QKeySequence::StandardKey key, const QKeySequence& fallback)
{
    QList<QKeySequence> keys = QKeySequence::keyBindings(key);
    if (keys.isEmpty() && !fallback.isEmpty())
        keys.append(fallback);
    return keys;
}

namespace {

void updateToolTip(QAction* action)
{
    QString text = action->text();
    text.remove(QLatin1Char('&'));
    text.remove(QStringLiteral("…"));
    const QKeySequence key = action->shortcut();
    const QString tip = key.isEmpty() ? text : QStringLiteral("%1 (%2)").arg(text, key.toString(QKeySequence::NativeText));
    action->setToolTip(tip);  // unchanged text emits nothing, so this does not recurse
}

}  // namespace

void nameShortcutInToolTip(QAction* action)
{
    updateToolTip(action);
    QObject::connect(action, &QAction::changed, action, [action] { updateToolTip(action); });
}

}  // namespace curves::app
