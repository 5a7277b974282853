#pragma once
// Recovery files: what autosave writes while a document has unsaved changes, and what the next
// start offers back after a crash or a kill. A store is a folder (by default under
// QStandardPaths::AppLocalDataLocation) with one sub-folder per document being edited:
//     <store>/<id>/document.curves   the snapshot, a project file, written atomically
//     <store>/<id>/info.json         where the document belongs (its file, or its untitled name)
//     <store>/<id>/lock              a QLockFile with the owner's PID
// A running window holds its entry's lock, so no other window or instance lists or takes it; an
// entry whose owner has died has a stale lock, and is recoverable.

#include "io/io_error.h"

#include <QByteArray>
#include <QDateTime>
#include <QString>

#include <memory>
#include <mutex>
#include <optional>
#include <vector>

class QLockFile;

namespace curves::io {

// Where a recovered document goes back to.
struct RecoveryInfo {
    QString originalPath;  // the project file it was opened from or saved to; empty if never saved
    QString untitledName;  // without a path: the name it was shown under ("chapter-cubic.curves")
    friend bool operator==(const RecoveryInfo&, const RecoveryInfo&) = default;
};

// A recoverable document, as the recovery dialog lists it.
struct RecoveryEntry {
    QString id;
    QString documentFile;  // <store>/<id>/document.curves
    RecoveryInfo info;
    QDateTime savedAt;     // when autosave last wrote it
    qint64 bytes = 0;
    [[nodiscard]] QString displayName() const;  // the file's name, the untitled name, or "Untitled"
};

[[nodiscard]] QString defaultRecoveryStore();

// One document's entry, locked for as long as this object lives. Writes may come from another
// thread than the one that removes it; after remove() every write is refused.
class RecoverySlot {
public:
    // A new entry in `store`, locked; null, with the reason in `error`, if it cannot be made.
    [[nodiscard]] static std::unique_ptr<RecoverySlot> create(const QString& store, Error* error = nullptr);
    // Takes over the entry `id` of a document whose owner is gone (after a recovery); null if
    // someone holds it.
    [[nodiscard]] static std::unique_ptr<RecoverySlot> claim(const QString& store, const QString& id);
    ~RecoverySlot();
    RecoverySlot(const RecoverySlot&) = delete;
    RecoverySlot& operator=(const RecoverySlot&) = delete;

    // Writes the info, then the snapshot, each atomically and synced (writeFileAtomically).
    [[nodiscard]] std::optional<Error> write(const QByteArray& project, const RecoveryInfo& info);
    // Deletes the entry (its files, folder and lock): the document was saved or closed.
    void remove();

    [[nodiscard]] const QString& id() const noexcept { return m_id; }
    [[nodiscard]] QString documentFile() const;

private:
    RecoverySlot(QString folder, QString id, std::unique_ptr<QLockFile> lock);
    QString m_folder, m_id;
    std::unique_ptr<QLockFile> m_lock;
    std::mutex m_mutex;
    bool m_removed = false;
    std::optional<RecoveryInfo> m_writtenInfo;  // written once, again only when it changes
};

// The entries of `store` whose owners are gone, newest first. Entries that never got a snapshot
// (killed before the first write ended) are removed on the way.
[[nodiscard]] std::vector<RecoveryEntry> recoverableEntries(const QString& store);

// Deletes an entry whose owner is gone (Discard in the recovery dialog); false if it is held.
bool discardEntry(const QString& store, const QString& id);

}  // namespace curves::io
