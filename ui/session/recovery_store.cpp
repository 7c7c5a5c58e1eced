// SPDX-License-Identifier: MIT
#include "ui/session/recovery_store.h"

#include "core/io/atomic_file_writer.h"
#include "core/io/parse_error.h"
#include "ui/session/project_file.h"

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
#include <cerrno>
#include <filesystem>
#include <stdexcept>
#include <string_view>
#include <system_error>


namespace motioncuts {

namespace {

constexpr int MetaFormatVersion = 1;
// A listing holds an orphan's lock for a moment; a claim waits that long rather than fail.
constexpr int ClaimWaitMs = 300;

const QString ProjectSuffix = QStringLiteral(".mcproj");
const QString MetaSuffix = QStringLiteral(".meta.json");
const QString LockSuffix = QStringLiteral(".lock");

std::string quoted(const QString& path) { return "'" + path.toStdString() + "'"; }

std::filesystem::path fsPath(const QString& path)
{
    return std::filesystem::path(QFile::encodeName(path).toStdString());
}

QString slotFile(const QString& folder, const QString& id, const QString& suffix)
{
    return QDir(folder).filePath(id + suffix);
}

/// Slot names are the store's own UUIDs; anything else in the folder is not ours.
bool isSlotId(const QString& id)
{
    const QUuid uuid = QUuid::fromString(id);
    return !uuid.isNull() && uuid.toString(QUuid::WithoutBraces) == id;
}

void requireSlotId(const QString& id)
{
    if (!isSlotId(id))
        throw std::invalid_argument("RecoveryStore: " + quoted(id) + " is not a recovery slot id");
}

std::unique_ptr<QLockFile> makeLock(const QString& folder, const QString& id)
{
    auto lock = std::make_unique<QLockFile>(slotFile(folder, id, LockSuffix));
    // Qt's default also calls a lock stale once it is 30 s old; then only the owner's flock()
    // (not on every file system) would keep a live editor's session from the next one.
    // Only a dead owner may make it stale.
    lock->setStaleLockTime(0);
    return lock;
}

std::runtime_error lockError(const QLockFile& lock, const QString& path)
{
    std::string reason;
    switch (lock.error()) {
    case QLockFile::PermissionError:
        reason = "permission denied";
        break;
    case QLockFile::LockFailedError:
        reason = "another MotionCuts holds it";
        break;
    default:
        reason = "it could not be created or written (is the disk full?)";
        break;
    }
    return std::runtime_error("cannot lock the recovery file " + quoted(path) + ": " + reason);
}

void removeFile(const QString& path)
{
    QFile file(path);
    if (file.exists() && !file.remove())
        throw std::runtime_error(
            "cannot remove the recovery file " + quoted(path) + ": " + file.errorString().toStdString());
}

RecoverableSession readSession(const QString& folder, const QString& id)
{
    RecoverableSession session;
    session.id = id;
    session.projectPath = slotFile(folder, id, ProjectSuffix);

    // The metadata only describes the session; without it the project is still restorable.
    QFile meta(slotFile(folder, id, MetaSuffix));
    if (meta.open(QIODevice::ReadOnly)) {
        const QJsonObject root = QJsonDocument::fromJson(meta.readAll()).object();
        if (root.value(QStringLiteral("format")).toString() == QStringLiteral("motioncuts-recovery")) {
            session.title = root.value(QStringLiteral("title")).toString();
            session.clipPath = root.value(QStringLiteral("clip")).toString();
            session.documentPath = root.value(QStringLiteral("document")).toString();
            session.appVersion = root.value(QStringLiteral("app_version")).toString();
            session.lastChanged
                = QDateTime::fromString(root.value(QStringLiteral("last_changed")).toString(), Qt::ISODateWithMs)
                      .toLocalTime();
        }
    }
    try {
        session.clipPath = ProjectFile::load(session.projectPath).clipPath;
    } catch (const std::exception& e) {
        session.error = QString::fromStdString(e.what()); // ParseError: "path:line:column: message"
    }
    if (session.title.isEmpty())
        session.title = session.clipPath.isEmpty() ? QCoreApplication::translate("RecoveryStore", "Untitled session")
                                                   : QFileInfo(session.clipPath).fileName();
    if (!session.lastChanged.isValid())
        session.lastChanged = QFileInfo(session.projectPath).lastModified();
    return session;
}

} // namespace

QString RecoveryStore::defaultFolder()
{
    return QDir(QStandardPaths::writableLocation(QStandardPaths::AppDataLocation)).filePath(QStringLiteral("recovery"));
}

RecoveryStore::RecoveryStore(QString folder)
    : m_folder(std::move(folder))
{
    if (m_folder.isEmpty())
        throw std::invalid_argument("RecoveryStore: empty folder");
}

RecoveryStore::~RecoveryStore() = default;

QString RecoveryStore::projectPath() const { return isOpen() ? slotFile(m_folder, m_id, ProjectSuffix) : QString(); }

void RecoveryStore::open()
{
    if (isOpen())
        return;
    std::error_code ec;
    if (std::filesystem::create_directories(fsPath(m_folder), ec))
        // Recovery copies are the user's work: readable by the user only.
        std::filesystem::permissions(fsPath(m_folder), std::filesystem::perms::owner_all, ec);
    if (ec)
        throw std::runtime_error(
            "cannot create the recovery folder " + quoted(m_folder) + ": " + AtomicFileWriter::reasonFor(ec.value()));
    removeLeftovers();
    const QString id = QUuid::createUuid().toString(QUuid::WithoutBraces);
    auto lock = makeLock(m_folder, id);
    if (!lock->tryLock(0))
        throw lockError(*lock, lock->fileName());
    m_lock = std::move(lock);
    m_id = id;
}

void RecoveryStore::save(
    const ProjectFile& project, const QString& title, const QString& documentPath, const QDateTime& lastChanged)
{
    open();
    // The project first: a crash between the two writes leaves the newest work with the
    // previous description, never a description of work that is not there.
    project.save(projectPath());
    writeMeta(project, title, documentPath, lastChanged.isValid() ? lastChanged : QDateTime::currentDateTime());
    // Both went through AtomicFileWriter: temporary, fsync, rename, fsync of the folder.
}

void RecoveryStore::writeMeta(
    const ProjectFile& project, const QString& title, const QString& documentPath, const QDateTime& lastChanged) const
{
    QJsonObject root;
    root[QStringLiteral("format")] = QStringLiteral("motioncuts-recovery");
    root[QStringLiteral("version")] = MetaFormatVersion;
    root[QStringLiteral("title")] = title;
    // Kept here too so a session whose project became unreadable still says what it was.
    root[QStringLiteral("clip")] = project.clipPath;
    root[QStringLiteral("document")] = documentPath;
    root[QStringLiteral("last_changed")] = lastChanged.toUTC().toString(Qt::ISODateWithMs);
    root[QStringLiteral("app_version")] = QStringLiteral(MOTIONCUTS_VERSION);
    const QByteArray json = QJsonDocument(root).toJson(QJsonDocument::Indented);
    AtomicFileWriter::writeFile(fsPath(slotFile(m_folder, m_id, MetaSuffix)),
        std::string_view(json.constData(), size_t(json.size())), /*overwrite=*/true);
}

void RecoveryStore::discard()
{
    if (!isOpen())
        return;
    removeSlotFiles(m_folder, m_id);
    m_lock.reset(); // unlocks, which removes the lock file
    m_id.clear();
}

bool RecoveryStore::claim(const QString& id)
{
    requireSlotId(id);
    if (isOpen())
        throw std::logic_error("RecoveryStore::claim while the store holds slot " + m_id.toStdString());
    if (!QFileInfo::exists(slotFile(m_folder, id, ProjectSuffix)))
        return false;
    auto lock = makeLock(m_folder, id);
    if (!lock->tryLock(ClaimWaitMs)) {
        if (lock->error() == QLockFile::LockFailedError)
            return false;
        throw lockError(*lock, lock->fileName());
    }
    // Another editor may have restored and discarded it while we waited for the lock.
    if (!QFileInfo::exists(slotFile(m_folder, id, ProjectSuffix)))
        return false;
    m_lock = std::move(lock);
    m_id = id;
    return true;
}

QList<RecoverableSession> RecoveryStore::orphans(const QString& folder)
{
    const QFileInfo info(folder);
    if (!info.exists())
        return {};
    if (!info.isDir() || !info.isReadable() || !info.isExecutable())
        throw std::runtime_error("cannot list the recovery folder " + quoted(folder) + ": "
            + (info.isDir() ? "permission denied" : "it is not a folder"));
    QList<RecoverableSession> sessions;
    const QStringList projects = QDir(folder).entryList({ QLatin1Char('*') + ProjectSuffix }, QDir::Files);
    for (const QString& name : projects) {
        const QString id = name.chopped(ProjectSuffix.size());
        if (!isSlotId(id))
            continue;
        // Taking the lock is the test: it succeeds for an absent or stale lock only. It is
        // released (and its file removed) when `lock` goes out of scope.
        auto lock = makeLock(folder, id);
        if (!lock->tryLock(0) && lock->error() == QLockFile::LockFailedError)
            continue; // a live editor's session
        RecoverableSession session = readSession(folder, id);
        if (!lock->isLocked() && session.readable())
            session.error = QString::fromStdString(lockError(*lock, lock->fileName()).what());
        sessions.append(session);
    }
    std::stable_sort(sessions.begin(), sessions.end(),
        [](const RecoverableSession& a, const RecoverableSession& b) { return a.lastChanged > b.lastChanged; });
    return sessions;
}

bool RecoveryStore::discardOrphan(const QString& folder, const QString& id)
{
    requireSlotId(id);
    auto lock = makeLock(folder, id);
    if (!lock->tryLock(ClaimWaitMs)) {
        if (lock->error() == QLockFile::LockFailedError)
            return false;
        throw lockError(*lock, lock->fileName());
    }
    removeSlotFiles(folder, id);
    return true;
}

void RecoveryStore::removeSlotFiles(const QString& folder, const QString& id)
{
    // The project first: once it is gone the slot is no longer offered, whatever remains.
    removeFile(slotFile(folder, id, ProjectSuffix));
    removeFile(slotFile(folder, id, MetaSuffix));
    // Temporaries of a write the owner did not live to finish.
    const QStringList temporaries
        = QDir(folder).entryList({ QLatin1Char('.') + id + QStringLiteral(".*.tmp-*") }, QDir::Files | QDir::Hidden);
    for (const QString& name : temporaries)
        removeFile(QDir(folder).filePath(name));
}

void RecoveryStore::removeLeftovers() const
{
    // A discard() interrupted after the project was removed leaves metadata, lock or
    // temporaries that nothing would ever list; sweep those whose owner is gone.
    QStringList ids;
    const QStringList names
        = QDir(m_folder).entryList({ QLatin1Char('*') + MetaSuffix, QLatin1Char('*') + LockSuffix }, QDir::Files);
    for (const QString& name : names) {
        const QString id = name.section(QLatin1Char('.'), 0, 0);
        if (isSlotId(id) && !ids.contains(id) && !QFileInfo::exists(slotFile(m_folder, id, ProjectSuffix)))
            ids.append(id);
    }
    for (const QString& id : ids) {
        auto lock = makeLock(m_folder, id);
        if (!lock->tryLock(0))
            continue; // a live editor that has not saved yet, or no permission: not ours to sweep
        try {
            removeSlotFiles(m_folder, id);
        } catch (const std::runtime_error&) {
            // Sweeping is housekeeping; a file that will not go is no reason to fail open().
        }
    }
}

} // namespace motioncuts
