// SPDX-License-Identifier: MIT
#include "ui/session/session_recovery.h"

#include "core/io/parse_error.h"
#include "ui/dialogs/error_dialog.h"
#include "ui/dialogs/user_dialogs.h"
#include "ui/session/autosave_timer.h"
#include "ui/session/editor_session.h"
#include "ui/session/project_file.h"

#include <QFileInfo>
#include <QUndoStack>

namespace motioncuts {

SessionRecovery::SessionRecovery(EditorSession* session, const QString& folder, QObject* parent)
    : QObject(parent)
    , m_session(session)
    , m_store(folder)
    , m_autosave(std::make_unique<AutosaveTimer>(m_store, [session] { return session->snapshot(); }))
{
    connect(m_autosave.get(), &AutosaveTimer::recoveryFailed, this, &SessionRecovery::failed);
    connect(m_session, &EditorSession::contentChanged, this, &SessionRecovery::onSessionChanged);
    connect(m_session, &EditorSession::titleChanged, this, &SessionRecovery::onSessionChanged);
    connect(m_session->undoStack(), &QUndoStack::indexChanged, this, &SessionRecovery::onSessionChanged);
}

// A session destroyed without sessionClosed() (a crash-like exit) keeps its copy.
SessionRecovery::~SessionRecovery() = default;

void SessionRecovery::onSessionChanged()
{
    const QString project = m_session->projectPath();
    m_autosave->setTitle(QFileInfo(project.isEmpty() ? m_session->clipPath() : project).fileName());
    m_autosave->setDocumentPath(project);
    if (m_session->isModified())
        m_autosave->markChanged();
    else if (m_store.isOpen() || m_autosave->hasUnsavedChange())
        m_autosave->discardRecovery(); // saved, or undone back to the saved state
}

void SessionRecovery::sessionClosed()
{
    m_autosave->discardRecovery();
}

bool SessionRecovery::offerRestore(UserDialogs* dialogs, QWidget* parent)
{
    QList<RecoverableSession> orphans;
    try {
        orphans = RecoveryStore::orphans(m_store.folder());
    } catch (const std::exception& error) {
        dialogs->showError(parent, tr("Cannot look for unsaved sessions"), QString::fromStdString(error.what()), {});
        return false;
    }
    if (orphans.isEmpty())
        return false;
    const UserDialogs::RecoveryChoice choice = dialogs->chooseRecovery(parent, orphans);
    for (const QString& id : choice.discard) {
        try {
            RecoveryStore::discardOrphan(m_store.folder(), id);
        } catch (const std::exception& error) {
            dialogs->showError(parent, tr("Cannot discard an unsaved session"), QString::fromStdString(error.what()), {});
        }
    }
    for (const QString& id : choice.restore) {
        const auto orphan = std::find_if(orphans.begin(), orphans.end(), [&](const RecoverableSession& s) { return s.id == id; });
        if (orphan == orphans.end() || !orphan->readable())
            continue;
        // Claimed before reading, so a second editor started at the same time cannot take
        // the same session; its autosaves then go on in this slot.
        if (m_store.isOpen() || !m_store.claim(id)) {
            dialogs->showError(parent, tr("Session already restored"),
                               tr("Another MotionCuts window has restored %1.").arg(orphan->title), {});
            continue;
        }
        try {
            const ProjectFile project = ProjectFile::load(orphan->projectPath);
            return m_session->restoreProject(project, orphan->documentPath);
        } catch (const ParseError& error) {
            dialogs->showError(parent, tr("Cannot restore %1").arg(orphan->title), ErrorDialog::describe(error), ErrorDialog::details(error));
        }
    }
    return false;
}

} // namespace motioncuts
