#include "app/autosaver.h"

#include "io/project_writer.h"
#include "model/document.h"

#include <QCoreApplication>
#include <QSettings>
#include <QThreadPool>
#include <QUndoStack>

namespace curves::app {

int autosaveSecondsSetting()
{
    return std::max(0, QSettings().value(QStringLiteral("files/autosaveSeconds"), defaultAutosaveSeconds).toInt());
}

bool backupOnSaveSetting()
{
    return QSettings().value(QStringLiteral("files/backup"), false).toBool();
}

namespace {
// One writer thread for every window: writes never overlap, and the GUI thread never waits.
QThreadPool& writerPool()
{
    static QThreadPool* pool = [] {
        auto* p = new QThreadPool(QCoreApplication::instance());
        p->setMaxThreadCount(1);
        return p;
    }();
    return *pool;
}
}  // namespace

Autosaver::Autosaver(model::Document& document, std::function<io::RecoveryInfo()> where, QString store, QObject* parent)
    : QObject(parent), m_document(document), m_where(std::move(where)), m_store(std::move(store))
{
    auto changed = [this] { documentChanged(); };
    connect(&document, &model::Document::modelReset, this, changed);
    connect(&document, &model::Document::curveInserted, this, changed);
    connect(&document, &model::Document::curveRemoved, this, changed);
    connect(&document, &model::Document::curveMoved, this, changed);
    connect(&document, &model::Document::pointsChanged, this, changed);
    connect(&document, &model::Document::pointsInserted, this, changed);
    connect(&document, &model::Document::pointsRemoved, this, changed);
    connect(&document, &model::Document::curveChanged, this, changed);
    connect(&document, &model::Document::documentPropertiesChanged, this, changed);
    connect(&document.undoStack(), &QUndoStack::cleanChanged, this, &Autosaver::cleanChanged);
    connect(&m_timer, &QTimer::timeout, this, &Autosaver::autosaveNow);
}

Autosaver::~Autosaver()
{
    waitForWrite();
}

void Autosaver::setIntervalSeconds(int seconds)
{
    m_seconds = std::max(0, seconds);
    if (m_seconds == 0)
        m_timer.stop();
    else
        m_timer.start(m_seconds * 1000);
}

void Autosaver::adopt(std::unique_ptr<io::RecoverySlot> slot)
{
    waitForWrite();
    if (m_slot)
        m_slot->remove();
    m_slot = std::move(slot);
    m_changedSinceWrite = false;  // its snapshot is the document as it now is
}

bool Autosaver::autosaveNow()
{
    if (m_writing || !m_changedSinceWrite || m_document.undoStack().isClean())
        return false;
    if (!m_slot) {
        io::Error error;
        m_slot = io::RecoverySlot::create(m_store, &error);
        if (!m_slot) {
            emit written(error.text());
            return false;
        }
    }
    m_writing = true;
    m_changedSinceWrite = false;
    // copied here, serialised there: the copy is the only work on the GUI thread
    writerPool().start([this, slot = m_slot, project = m_document.project(), info = m_where()] {
        const auto error = slot->write(io::writeProject(project), info);
        const QString message = error ? error->text() : QString();
        QMetaObject::invokeMethod(this, [this, message] {
            m_writing = false;
            emit written(message);
        }, Qt::QueuedConnection);
    });
    return true;
}

void Autosaver::waitForWrite()
{
    if (!m_writing)
        return;
    writerPool().waitForDone();
    QCoreApplication::sendPostedEvents(this, QEvent::MetaCall);  // the write's completion
}

void Autosaver::discard()
{
    waitForWrite();
    if (m_slot)
        m_slot->remove();
    m_slot.reset();
    m_changedSinceWrite = false;
}

QString Autosaver::recoveryFile() const
{
    return m_slot ? m_slot->documentFile() : QString();
}

void Autosaver::documentChanged()
{
    m_changedSinceWrite = true;
}

void Autosaver::cleanChanged(bool clean)
{
    if (clean)
        discard();  // the file on disk is the document: nothing to recover
    else
        m_changedSinceWrite = true;
}

}  // namespace curves::app
