// SPDX-License-Identifier: MIT
#pragma once

#include <QDateTime>
#include <QString>

namespace motioncuts {

/// An unsaved session left in the recovery folder by an editor that did not quit cleanly
/// (its lock is stale or gone), as RecoveryStore::orphans() lists it.
struct RecoverableSession {
    QString id; ///< the slot; pass to RecoveryStore::claim() or discardOrphan()
    QString title; ///< what the editor showed as the document's name
    QString clipPath; ///< the clip the session edits (from the project, else the metadata)
    QString documentPath; ///< the user's project file the session came from; empty if never saved
    QDateTime lastChanged; ///< the session's last change, local time; the file's time if unknown
    QString appVersion; ///< the MotionCuts version that wrote it; empty if unknown
    QString projectPath; ///< the recovery project: ProjectFile::load(projectPath) restores it
    QString error; ///< why the recovery project cannot be read (ParseError text); empty when it can

    bool readable() const { return error.isEmpty(); }
};

} // namespace motioncuts
