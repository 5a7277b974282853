#pragma once
// Long work off the GUI thread, with a progress dialog once it takes long enough to notice
// (300 ms): the window repaints meanwhile, and Cancel (where offered) returns at once. The work
// runs on a pool thread and must use only what it was given by value: after a Cancel it may still
// be running, and its result is thrown away, so everything stays as it was.

#include <QString>

#include <chrono>
#include <functional>
#include <memory>
#include <optional>

class QWidget;

namespace curves::app {

inline constexpr std::chrono::milliseconds defaultProgressDelay{300};
// Tests show the dialog at once (0 ms) to press its Cancel.
void setProgressDelay(std::chrono::milliseconds delay);

enum class Cancel { Offered, NotOffered };

// True when `work` finished; false when the user cancelled it.
bool runWithProgress(QWidget* parent, const QString& label, std::function<void()> work, Cancel cancel = Cancel::Offered);

// The work's result, or nothing when the user cancelled it.
template <typename T>
std::optional<T> runWithProgress(QWidget* parent, const QString& label, std::function<T()> work, Cancel cancel = Cancel::Offered)
{
    auto result = std::make_shared<std::optional<T>>();
    const bool finished = runWithProgress(parent, label, std::function<void()>([result, work = std::move(work)] { *result = work(); }), cancel);
    if (!finished)
        return std::nullopt;
    return std::move(*result);
}

}  // namespace curves::app
