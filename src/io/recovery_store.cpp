#include "io/recovery_store.h"

#include "io/project_file.h"

#include <QCoreApplication>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QJsonDocument>
#include <QJsonObject>
#include <QLockFile>
#include <QStandardPaths>
#include <QUuid>

#include <algorithm>

namespace curves::io {

namespace {

const QString documentName = QStringLiteral("document.curves");
const QString infoName = QStringLiteral("info.json");
const QString lockName = QStringLiteral("lock");

QString tr(const char* text)
{
    return QCoreApplication::translate("RecoveryStore", text);
}

// Locked now, or null: the lock of a live owner is never stale, however old (setStaleLockTime(0));
// a dead owner's lock is (QLockFile checks the PID), and is taken over.
std::unique_ptr<QLockFile> tryLock(const QString& folder)
{
    auto lock = std::make_unique<QLockFile>(QDir(folder).filePath(lockName));
    lock->setStaleLockTime(0);
    if (!lock->tryLock(0))
        return nullptr;
    return lock;
}

std::optional<RecoveryInfo> readInfo(const QString& folder)
{
    QFile file(QDir(folder).filePath(infoName));
    if (!file.open(QIODevice::ReadOnly))
        return std::nullopt;
    const QJsonDocument doc = QJsonDocument::fromJson(file.readAll());
    if (!doc.isObject())
        return std::nullopt;
    const QJsonObject o = doc.object();
    return RecoveryInfo{o.value(QStringLiteral("originalPath")).toString(), o.value(QStringLiteral("untitledName")).toString()};
}

void removeFolder(const QString& folder, std::unique_ptr<QLockFile> lock)
{
    QDir dir(folder);
    dir.remove(documentName);
    dir.remove(infoName);
    lock.reset();  // unlocks: deletes the lock file
    QDir().rmdir(folder);
}

}  // namespace

QString RecoveryEntry::displayName() const
{
    if (!info.originalPath.isEmpty())
        return QFileInfo(info.originalPath).fileName();
    return info.untitledName.isEmpty() ? tr("Untitled") : info.untitledName;
}

QString defaultRecoveryStore()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppLocalDataLocation)).filePath(QStringLiteral("recovery"));
}

RecoverySlot::RecoverySlot(QString folder, QString id, std::unique_ptr<QLockFile> lock)
    : m_folder(std::move(folder)), m_id(std::move(id)), m_lock(std::move(lock))
{
}

RecoverySlot::~RecoverySlot() = default;  // the lock is released; the entry stays for recovery

std::unique_ptr<RecoverySlot> RecoverySlot::create(const QString& store, Error* error)
{
    const QString id = QUuid::createUuid().toString(QUuid::WithoutBraces);
    const QString folder = QDir(store).filePath(id);
    if (!QDir().mkpath(folder)) {
        if (error)
            *error = Error{folder, QString(), tr("the recovery folder cannot be made; check that it is writable")};
        return nullptr;
    }
    auto lock = tryLock(folder);
    if (!lock) {
        if (error)
            *error = Error{folder, QString(), tr("the recovery folder cannot be locked; check that it is writable")};
        return nullptr;
    }
    return std::unique_ptr<RecoverySlot>(new RecoverySlot(folder, id, std::move(lock)));
}

std::unique_ptr<RecoverySlot> RecoverySlot::claim(const QString& store, const QString& id)
{
    const QString folder = QDir(store).filePath(id);
    if (!QFileInfo(folder).isDir())
        return nullptr;
    auto lock = tryLock(folder);
    if (!lock)
        return nullptr;
    auto slot = std::unique_ptr<RecoverySlot>(new RecoverySlot(folder, id, std::move(lock)));
    slot->m_writtenInfo = readInfo(folder);
    return slot;
}

QString RecoverySlot::documentFile() const
{
    return QDir(m_folder).filePath(documentName);
}

std::optional<Error> RecoverySlot::write(const QByteArray& project, const RecoveryInfo& info)
{
    const std::lock_guard guard(m_mutex);
    if (m_removed)
        return std::nullopt;  // saved or closed meanwhile: nothing to keep
    if (m_writtenInfo != info) {
        QJsonObject o;
        o.insert(QStringLiteral("originalPath"), info.originalPath);
        o.insert(QStringLiteral("untitledName"), info.untitledName);
        if (auto e = writeFileAtomically(QDir(m_folder).filePath(infoName), QJsonDocument(o).toJson()))
            return e;
        m_writtenInfo = info;
    }
    return writeFileAtomically(documentFile(), project);
}

void RecoverySlot::remove()
{
    const std::lock_guard guard(m_mutex);
    if (m_removed)
        return;
    m_removed = true;
    removeFolder(m_folder, std::move(m_lock));
}

std::vector<RecoveryEntry> recoverableEntries(const QString& store)
{
    std::vector<RecoveryEntry> entries;
    const QDir dir(store);
    for (const QString& id : dir.entryList(QDir::Dirs | QDir::NoDotAndDotDot)) {
        const QString folder = dir.filePath(id);
        auto lock = tryLock(folder);
        if (!lock)
            continue;  // a running window's
        const QFileInfo document(QDir(folder).filePath(documentName));
        const auto info = readInfo(folder);
        if (!document.isFile() || !info) {
            removeFolder(folder, std::move(lock));  // never got a snapshot: nothing to recover
            continue;
        }
        entries.push_back({id, document.filePath(), *info, document.lastModified(), document.size()});
    }
    std::sort(entries.begin(), entries.end(), [](const RecoveryEntry& a, const RecoveryEntry& b) { return a.savedAt > b.savedAt; });
    return entries;
}

bool discardEntry(const QString& store, const QString& id)
{
    const QString folder = QDir(store).filePath(id);
    auto lock = tryLock(folder);
    if (!lock)
        return false;
    removeFolder(folder, std::move(lock));
    return true;
}

}  // namespace curves::io
