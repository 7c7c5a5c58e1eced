// SPDX-License-Identifier: MIT
#pragma once

#include <QDateTime>
#include <QObject>
#include <QString>
#include <QTimer>

#include <chrono>
#include <functional>

namespace motioncuts {

class RecoveryStore;
struct ProjectFile;

/// Writes a session's recovery copy shortly after it changes: the first unsaved change
/// starts a single-shot timer and every change until it fires rides along, so a burst of
/// edits costs one write and a continuous stream of edits cannot postpone it. A failed write
/// (full disk, folder gone) is kept as lastError(), reported once per distinct message, and
/// retried one interval later.
class AutosaveTimer : public QObject {
    Q_OBJECT
public:
    /// The delay from the first unsaved change to its write. Below the 2 s so the
    /// write itself (two fsyncs) and a busy event loop still fit.
    static constexpr std::chrono::milliseconds DefaultInterval { 1500 };

    /// `snapshot` returns the session as it is now; called on this object's thread when a
    /// write is due. `store` is not owned and must outlive this object.
    AutosaveTimer(RecoveryStore& store, std::function<ProjectFile()> snapshot, QObject* parent = nullptr);

    void setInterval(std::chrono::milliseconds interval);
    std::chrono::milliseconds interval() const { return m_timer.intervalAsDuration(); }

    /// What the recovery dialog will call the session (e.g. the document's file name).
    void setTitle(const QString& title) { m_title = title; }
    /// The user's project file the session was opened from or saved as; empty if none.
    void setDocumentPath(const QString& path) { m_documentPath = path; }

    /// The session changed: a write is due at most interval() from the first unsaved change.
    void markChanged();
    /// Writes now if a change is unsaved. False when the write failed (see lastError()).
    bool flushNow();
    /// The session was saved cleanly or closed: nothing is pending and the recovery copy is
    /// removed (RecoveryStore::discard). False when removing failed (see lastError()).
    bool discardRecovery();

    bool hasUnsavedChange() const { return m_pending; }
    /// The last failure's message (names the file and the reason); empty after a success.
    const QString& lastError() const { return m_lastError; }

signals:
    /// A recovery copy was written to `path`.
    void recoverySaved(const QString& path);
    /// Writing or removing the recovery copy failed; `message` names the file and the reason.
    /// Not repeated while the same failure recurs.
    void recoveryFailed(const QString& message);

private:
    void fail(const QString& message);

    RecoveryStore& m_store;
    std::function<ProjectFile()> m_snapshot;
    QTimer m_timer;
    QString m_title;
    QString m_documentPath;
    QDateTime m_lastChange;
    QString m_lastError;
    bool m_pending = false;
};

} // namespace motioncuts
