// SPDX-License-Identifier: MIT
#include "ui/views/segment_count_label.h"

#include "ui/session/cut_document.h"
#include "ui/workers/segmentation_output.h"

namespace motioncuts {

SegmentCountLabel::SegmentCountLabel(CutDocument* document, QWidget* parent)
    : QLabel(parent)
    , m_document(document)
{
    auto edited = [this] {
        if (m_state == State::Failed)
            m_state = State::Idle; // the failure described the cuts before this edit
        refresh();
    };
    connect(document, &CutDocument::changed, this, edited);
    connect(document, &CutDocument::handEditedChanged, this, edited);
    connect(document, &CutDocument::runChanged, this, &SegmentCountLabel::refresh);
    refresh();
}

void SegmentCountLabel::setBusy(bool busy)
{
    m_state = busy ? State::Busy : State::Idle;
    refresh();
}

void SegmentCountLabel::showFailed()
{
    m_state = State::Failed;
    refresh();
}

void SegmentCountLabel::refresh()
{
    if (m_state == State::Busy) {
        setText(tr("Segmenting…"));
        return;
    }
    if (m_state == State::Failed) {
        setText(tr("Segmentation failed"));
        return;
    }
    if (!m_document->hasClip()) {
        clear();
        return;
    }
    const int segments = m_document->segmentCount();
    const auto& run = m_document->run();
    if (!run) {
        setText(tr("%n segment(s)", nullptr, segments));
        return;
    }
    const QString ms = QString::number(run->result.seconds * 1000.0, 'f', 0);
    // Hand edits change the count, not the run's time: say which is which.
    setText(m_document->isHandEdited() ? tr("%n segment(s), edited (run: %1 ms)", nullptr, segments).arg(ms)
                                       : tr("%n segment(s) in %1 ms", nullptr, segments).arg(ms));
}

} // namespace motioncuts
