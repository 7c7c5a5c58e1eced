// SPDX-License-Identifier: MIT
#pragma once

#include "ui/session/recoverable_session.h"

#include <QDateTime>
#include <QList>
#include <QString>

#include <memory>

class QLockFile;

namespace motioncuts {

struct ProjectFile;

/// One editor session's crash-recovery copy: a slot in the recovery folder (never beside the
/// user's files) made of `<id>.mcproj` (a plain ProjectFile, so restoring is
/// ProjectFile::load), `<id>.meta.json` (title, document, time of the last change, version)
/// and `<id>.lock`, a QLockFile this store holds while the slot is its own.
///
/// A slot whose lock is held by a live process belongs to another editor open now and is
/// never listed or touched; a slot whose lock is stale (its process died) or absent (the
/// editor ended without discard()) is an orphan the next editor offers to restore.
/// Staleness is decided only by the owner's process id (QLockFile checks it is alive and
/// still the same program), never by the lock's age, so a long session keeps its slot.
/// Locks written on another host (a shared home folder) are never taken as stale.
///
/// Errors (folder not creatable or writable, full disk) throw std::runtime_error naming the
/// file and the reason; a failed save leaves the previous recovery copy complete.
class RecoveryStore {
public:
    /// QStandardPaths::AppDataLocation + "/recovery".
    static QString defaultFolder();

    /// Nothing touches the disk until open(), save() or claim().
    explicit RecoveryStore(QString folder = defaultFolder());
    /// Releases the lock but keeps the files: a session that was not discard()ed is offered
    /// for recovery next time, as after a crash.
    ~RecoveryStore();

    RecoveryStore(const RecoveryStore&) = delete;
    RecoveryStore& operator=(const RecoveryStore&) = delete;

    const QString& folder() const { return m_folder; }
    /// The slot this store holds; empty before open()/claim() and after discard().
    const QString& id() const { return m_id; }
    bool isOpen() const { return !m_id.isEmpty(); }
    /// Where save() writes the project; empty when not open.
    QString projectPath() const;

    /// Creates the folder (owner-only) if needed and locks a new, unique slot; does nothing
    /// when a slot is already held. Also removes leftovers of slots whose project is gone.
    void open();

    /// Writes the recovery copy atomically (temporary file, fsync, rename, fsync of the
    /// folder): the project first, then its metadata. Opens a slot first when none is held.
    /// `lastChanged` invalid: now.
    void save(const ProjectFile& project, const QString& title, const QString& documentPath = {},
        const QDateTime& lastChanged = {});

    /// Removes this slot's files and releases its lock (after a clean save or quit). A
    /// later save() opens a new slot. Throws when a file cannot be removed.
    void discard();

    /// Takes over an orphan, so this store's save() and discard() act on it. False when it is
    /// no orphan (a live editor holds it, or it is gone). Throws std::logic_error when this
    /// store already holds a slot, std::invalid_argument for an id that is no slot name.
    bool claim(const QString& id);

    /// The orphans in `folder`, newest change first; empty when the folder does not exist.
    /// A recovery project that cannot be read is listed with readable() false and the reason.
    /// Throws std::runtime_error when the folder exists but cannot be listed.
    static QList<RecoverableSession> orphans(const QString& folder = defaultFolder());

    /// Deletes an orphan's files. False when a live editor holds it (nothing is removed);
    /// true when it is gone afterwards. Throws when a file cannot be removed.
    static bool discardOrphan(const QString& folder, const QString& id);

private:
    static void removeSlotFiles(const QString& folder, const QString& id);
    void writeMeta(const ProjectFile& project, const QString& title, const QString& documentPath,
        const QDateTime& lastChanged) const;
    void removeLeftovers() const;

    QString m_folder;
    QString m_id;
    std::unique_ptr<QLockFile> m_lock;
};

} // namespace motioncuts
