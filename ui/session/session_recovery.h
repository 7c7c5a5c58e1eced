// SPDX-License-Identifier: MIT
#pragma once

#include "ui/session/recovery_store.h"

#include <QObject>
#include <QString>

#include <memory>

class QWidget;

namespace motioncuts {

class AutosaveTimer;
class EditorSession;
class UserDialogs;

/// Crash recovery for one editor session. Every unsaved change (cuts, labels, parameters,
/// ground truth, tolerance) reaches a recovery copy within 2 s (AutosaveTimer writing a
/// RecoveryStore slot in the application's data folder, never beside the user's files); a
/// clean save, an undo back to the saved state or a clean close removes it. At start the
/// copies of sessions whose editor died are offered back through UserDialogs.
class SessionRecovery : public QObject {
    Q_OBJECT
public:
    /// `session` is not owned and must outlive this object (destroy this one first). `folder`: the recovery folder
    /// (RecoveryStore::defaultFolder() for the real editor, a temporary one in tests).
    SessionRecovery(EditorSession* session, const QString& folder, QObject* parent = nullptr);
    ~SessionRecovery() override;

    /// Lists the orphaned sessions, asks which to restore or discard, and restores the
    /// first chosen into the session (the others stay for the next start). Returns whether
    /// one is being restored. Unreadable copies are reported and can only be discarded.
    bool offerRestore(UserDialogs* dialogs, QWidget* parent);
    /// The session ended cleanly (saved, or the user discarded its changes): no copy is kept.
    void sessionClosed();

    AutosaveTimer* autosave() const { return m_autosave.get(); }
    const QString& folder() const { return m_store.folder(); }

signals:
    /// Writing or removing the recovery copy failed; `message` names the file and reason.
    void failed(const QString& message);

private:
    void onSessionChanged();

    EditorSession* m_session;
    RecoveryStore m_store;
    std::unique_ptr<AutosaveTimer> m_autosave;
};

} // namespace motioncuts
