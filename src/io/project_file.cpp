#include "io/project_file.h"

#include "io/project_writer.h"

#include <QCoreApplication>
#include <QDateTime>
#include <QDir>
#include <QFile>
#include <QFileInfo>
#include <QRegularExpression>
#include <QSaveFile>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fcntl.h>
#include <unistd.h>

namespace curves::io {

namespace {
QString tr(const char* text)
{
    return QCoreApplication::translate("ProjectFile", text);
}
}  // namespace

std::variant<LoadedProject, Error> loadProject(const QString& path)
{
    const QFileInfo info(path);
    if (!info.exists())
        return Error{path, QString(), tr("no such file")};
    if (info.isDir())
        return Error{path, QString(), tr("is a folder, not a project file")};
    if (info.size() > maxFileBytes)
        return Error{path, QString(), tr("is %1 MiB; project files may be at most 256 MiB").arg(info.size() / (1024 * 1024))};
    QFile file(path);
    if (!file.open(QIODevice::ReadOnly))
        return Error{path, QString(), tr("cannot be read: %1").arg(file.errorString())};
    // the size read is the file's (QIODevice::read(n) reserves n bytes first): one byte more
    // tells that it grew since, and then the rest is read up to the limit
    const qint64 expected = std::min<qint64>(info.size(), maxFileBytes);
    QByteArray data = file.read(expected + 1);
    if (data.size() > expected && file.error() == QFileDevice::NoError)
        data += file.read(maxFileBytes + 1 - data.size());
    if (file.error() != QFileDevice::NoError)
        return Error{path, QString(), tr("cannot be read: %1").arg(file.errorString())};
    if (data.size() > maxFileBytes)
        return Error{path, QString(), tr("is larger than 256 MiB; project files may be at most that")};
    return readProject(data, path);
}

int removeStaleSaveTemporaries(const QString& path)
{
    const QFileInfo target(path);
    const QRegularExpression temporary(QStringLiteral("^%1\\.[A-Za-z0-9]{6}$").arg(QRegularExpression::escape(target.fileName())));
    const QDateTime staleBefore = QDateTime::currentDateTime().addSecs(-600);
    int removed = 0;
    const QDir dir = target.absoluteDir();
    for (const QFileInfo& f : dir.entryInfoList({target.fileName() + QStringLiteral(".??????")}, QDir::Files | QDir::Hidden))
        if (temporary.match(f.fileName()).hasMatch() && f.lastModified() < staleBefore && QFile::remove(f.absoluteFilePath()))
            ++removed;
    return removed;
}

std::optional<Error> writeFileAtomically(const QString& path, const QByteArray& data)
{
    return writeFileAtomically(path, [&data](ChunkedText& out) {
        out.append(std::string_view(data.constData(), std::size_t(data.size())));
    });
}

std::optional<Error> writeFileAtomically(const QString& path, const std::function<void(ChunkedText&)>& produce)
{
    removeStaleSaveTemporaries(path);
    QSaveFile file(path);
    // Unbuffered: with Qt's write buffer a short write (full disk, file size limit) is lost at
    // commit() and a truncated file replaces the old one (seen with Qt 6.4.2); unbuffered, write()
    // reports the short count and the save is cancelled.
    if (!file.open(QIODevice::WriteOnly | QIODevice::Unbuffered))
        return Error{path, QString(), tr("cannot be written: %1").arg(file.errorString())};
    QString failure;  // why a chunk could not be written
    qint64 total = 0;
    ChunkedText out([&](std::string_view chunk) {
        const qint64 written = file.write(chunk.data(), qint64(chunk.size()));
        if (written == qint64(chunk.size())) {
            total += written;
            return true;
        }
        failure = written < 0 || file.error() != QFileDevice::NoError
                     ? file.errorString()
                     : tr("only %1 of %2 bytes could be written (is the disk full?)").arg(total + written).arg(total + qint64(chunk.size()));
        return false;
    });
    produce(out);
    if (!out.flush()) {
        file.cancelWriting();
        return Error{path, QString(), tr("cannot be written: %1").arg(failure)};
    }
    // QSaveFile's commit() renames without syncing: make the data durable first, and check it
    // (a failing fdatasync is a write that may not have reached the disk)
    if (::fdatasync(file.handle()) != 0) {
        const QString reason = QString::fromLocal8Bit(std::strerror(errno));
        file.cancelWriting();
        return Error{path, QString(), tr("cannot be written: the data did not reach the disk (%1)").arg(reason)};
    }
    if (!file.commit())
        return Error{path, QString(), tr("cannot be written: %1").arg(file.errorString())};
    // and the rename itself: sync the folder, so that a reported save survives a power cut
    const QByteArray folder = QFile::encodeName(QFileInfo(path).absolutePath());
    const int dir = ::open(folder.constData(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
    const bool synced = dir >= 0 && ::fsync(dir) == 0;
    const QString reason = synced ? QString() : QString::fromLocal8Bit(std::strerror(errno));
    if (dir >= 0)
        ::close(dir);
    if (!synced)
        return Error{path, QString(), tr("was written, but its folder could not be synced (%1): save again before relying on it").arg(reason)};
    return std::nullopt;
}

std::optional<Error> backUpBeforeSave(const QString& path)
{
    QFile current(path);
    if (!current.exists())
        return std::nullopt;
    if (!current.open(QIODevice::ReadOnly))
        return Error{path, QString(), tr("cannot be read to back it up: %1").arg(current.errorString())};
    const QByteArray data = current.readAll();
    if (current.error() != QFileDevice::NoError)
        return Error{path, QString(), tr("cannot be read to back it up: %1").arg(current.errorString())};
    return writeFileAtomically(path + QStringLiteral(".bak"), data);
}

std::optional<Error> saveProject(const QString& path, const model::Project& project)
{
    return writeFileAtomically(path, [&project](ChunkedText& out) { writeProject(project, out); });
}

}  // namespace curves::io
