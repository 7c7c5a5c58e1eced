// SPDX-License-Identifier: MIT
#include "ui/library/library_link.h"

#include "ui/library/library_document.h"
#include "ui/session/cut_document.h"
#include "ui/session/editor_session.h"
#include "ui/session/project_file.h"
#include "ui/views/playback_controller.h"

#include <QFileInfo>

namespace motioncuts {

LibraryLink::LibraryLink(LibraryDocument* library, EditorSession* session, PlaybackController* playback, QObject* parent)
    : QObject(parent)
    , m_library(library)
    , m_session(session)
    , m_playback(playback)
{
    m_handEdits.setSingleShot(true);
    m_handEdits.setInterval(400);
    connect(&m_handEdits, &QTimer::timeout, this, &LibraryLink::pushHandEdits);
    connect(m_session->cuts(), &CutDocument::changed, this, [this] {
        if (m_library->isOpen() && m_session->cuts()->isHandEdited())
            m_handEdits.start();
    });
    // A behaviour's segment in another clip plays once that clip is on screen.
    connect(m_session, &EditorSession::segmentationApplied, this, &LibraryLink::playPending);
}

bool LibraryLink::openClip(int clip)
{
    if (clip < 0 || clip >= int(m_library->state().clips.size()))
        return false;
    if (m_handEdits.isActive()) {
        m_handEdits.stop();
        pushHandEdits(); // the clip being left keeps its edits
    }
    const LibraryClipState& state = m_library->state().clips[size_t(clip)];
    if (state.status == LibraryClipStatus::Segmented || state.status == LibraryClipStatus::HandEdited)
        return m_session->openSnapshot(m_library->projectFor(clip), {}, /*unsaved=*/false);
    return m_session->openClip(m_library->absolutePath(clip));
}

bool LibraryLink::playNext(int label)
{
    struct Occurrence {
        int clip, first, last;
    };
    std::vector<Occurrence> occurrences;
    const auto& clips = m_library->state().clips;
    for (size_t c = 0; c < clips.size(); ++c)
        for (int s = 0; s < clips[c].segmentCount() && s < int(clips[c].labels.size()); ++s)
            if (clips[c].labels[size_t(s)] == label)
                occurrences.push_back({int(c), clips[c].segmentFirstFrame(s), clips[c].segmentLastFrame(s)});
    if (occurrences.empty())
        return false;
    int& next = m_nextOccurrence[label];
    const Occurrence o = occurrences[size_t(next % int(occurrences.size()))];
    next = (next + 1) % int(occurrences.size());
    m_pendingFirst = o.first;
    m_pendingLast = o.last;
    if (QFileInfo(m_session->clipPath()) == QFileInfo(m_library->absolutePath(o.clip)) && !m_session->isOpeningClip()) {
        playPending();
        return true;
    }
    if (!openClip(o.clip)) {
        m_pendingFirst = m_pendingLast = -1;
        return false;
    }
    return true;
}

void LibraryLink::playPending()
{
    if (m_pendingFirst < 0)
        return;
    m_playback->setLoopRange(m_pendingFirst, m_pendingLast);
    m_playback->seek(m_pendingFirst);
    m_playback->play();
    m_pendingFirst = m_pendingLast = -1;
}

void LibraryLink::pushHandEdits()
{
    if (m_session->hasClip() && m_session->cuts()->isHandEdited())
        m_library->setHandEdits(m_session->clipPath(), m_session->cuts()->state(), m_session->params());
}

} // namespace motioncuts
