// SPDX-License-Identifier: MIT
#pragma once

#include <QObject>
#include <QString>
#include <QTimer>

#include <map>

namespace motioncuts {

class EditorSession;
class LibraryDocument;
class PlaybackController;

/// Joins the library to the editor: a clip opened from the library comes with its cuts,
/// labels and names; hand edits of a library clip go back to the library (kept as
/// hand-edited, never replaced by a run); and a behaviour's segments play one after the
/// other, across clips, each looped until the next is asked for.
class LibraryLink : public QObject {
    Q_OBJECT
public:
    /// None is owned; all must outlive the link.
    LibraryLink(LibraryDocument* library, EditorSession* session, PlaybackController* playback, QObject* parent = nullptr);

    /// Opens library clip `clip` (index in LibraryState::clips) in the session.
    bool openClip(int clip);
    /// Plays the next segment of behaviour `label` (opening its clip when needed). Returns
    /// false when the behaviour has no segment.
    bool playNext(int label);

private:
    void pushHandEdits();
    void playPending();

    LibraryDocument* m_library;
    EditorSession* m_session;
    PlaybackController* m_playback;
    QTimer m_handEdits; ///< a drag sends many edits: the library file is written once after them
    std::map<int, int> m_nextOccurrence; ///< per behaviour label
    int m_pendingFirst = -1;
    int m_pendingLast = -1;
};

} // namespace motioncuts
