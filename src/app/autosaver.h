#pragma once
// Autosave: while the document has unsaved changes, every N seconds (Preferences; 0: off) a
// snapshot of it is written to its recovery entry (io/recovery_store.h). The snapshot is copied on
// the GUI thread (a vector copy: ~10 ms for 1e6 points) and serialised and written on a pool
// thread, so a large document never freezes the window. When the document is saved (or undone
// back to its saved state) or closed, the entry is removed.

#include "io/recovery_store.h"

#include <QObject>
#include <QTimer>

#include <functional>
#include <memory>

namespace curves::model {
class Document;
}

namespace curves::app {

inline constexpr int defaultAutosaveSeconds = 60;
[[nodiscard]] int autosaveSecondsSetting();  // QSettings "files/autosaveSeconds"
[[nodiscard]] bool backupOnSaveSetting();     // QSettings "files/backup": keep NAME.curves.bak

class Autosaver final : public QObject {
    Q_OBJECT
    Q_DISABLE_COPY_MOVE(Autosaver)

public:
    // `where` says, at each write, where the document belongs (its path or untitled name).
    Autosaver(model::Document& document, std::function<io::RecoveryInfo()> where, QString store, QObject* parent = nullptr);
    ~Autosaver() override;  // waits for a write in flight; the entry stays (a crash-like end)

    void setIntervalSeconds(int seconds);  // 0 turns autosave off
    [[nodiscard]] int intervalSeconds() const noexcept { return m_seconds; }
    // Continues a recovered document's entry, so that it stays recoverable until saved.
    void adopt(std::unique_ptr<io::RecoverySlot> slot);
    // A snapshot now, if there are changes not yet autosaved; false if none was started.
    bool autosaveNow();
    // The document was saved or closed: its recovery entry goes.
    void discard();
    void waitForWrite();  // for tests and closing

    [[nodiscard]] bool isWriting() const noexcept { return m_writing; }
    [[nodiscard]] QString recoveryFile() const;  // empty before the first autosave

signals:
    // After each write: empty on success, else what went wrong (shown in the status bar).
    void written(const QString& error);

private:
    void documentChanged();
    void cleanChanged(bool clean);

    model::Document& m_document;
    std::function<io::RecoveryInfo()> m_where;
    QString m_store;
    std::shared_ptr<io::RecoverySlot> m_slot;  // shared with the write in flight
    QTimer m_timer;
    int m_seconds = 0;
    bool m_changedSinceWrite = false;
    bool m_writing = false;
};

}  // namespace curves::app
