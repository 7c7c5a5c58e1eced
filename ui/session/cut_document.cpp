// SPDX-License-Identifier: MIT
#include "ui/session/cut_document.h"

#include "ui/workers/background_release.h"
#include "ui/workers/segmentation_output.h"

#include <algorithm>
#include <stdexcept>
#include <string>
#include <utility>

namespace motioncuts {

CutDocument::CutDocument(QObject* parent)
    : QObject(parent)
{
    reset(1, 1);
    m_hasClip = false;
}

void CutDocument::reset(int firstFrame, int lastFrame)
{
    if (lastFrame < firstFrame)
        throw std::invalid_argument("CutDocument::reset: lastFrame < firstFrame");
    emit aboutToChange(1);
    m_firstFrame = firstFrame;
    m_lastFrame = lastFrame;
    m_state = CutState{{}, {0}, {defaultName(0)}};
    m_hasClip = true;
    setHandEdited(false);
    setRun(nullptr);
    emit changed();
}

void CutDocument::setRun(std::shared_ptr<const SegmentationOutput> run)
{
    if (run == m_run)
        return;
    releaseInBackground(std::exchange(m_run, std::move(run)));
    m_runWithoutGraph.reset();
    emit runChanged();
}

std::shared_ptr<const SegmentationOutput> CutDocument::runWithoutGraph() const
{
    if (!m_runWithoutGraph)
        m_runWithoutGraph = withoutGraph(m_run);
    return m_runWithoutGraph;
}

int CutDocument::segmentFirst(int segment) const
{
    return segment <= 0 ? m_firstFrame : m_state.cuts[size_t(segment - 1)];
}

int CutDocument::segmentLast(int segment) const
{
    return segment >= int(m_state.cuts.size()) ? m_lastFrame : m_state.cuts[size_t(segment)] - 1;
}

int CutDocument::segmentAt(int frame) const
{
    return m_state.segmentAt(frame);
}

int CutDocument::segmentLabel(int segment) const
{
    return m_state.labelOf(segment);
}

void CutDocument::setHandEdited(bool edited)
{
    if (edited == m_handEdited)
        return;
    m_handEdited = edited;
    emit handEditedChanged(edited);
}

void CutDocument::normalise(CutState& state) const
{
    for (size_t i = 0; i < state.cuts.size(); ++i) {
        const int cut = state.cuts[i];
        if (cut <= m_firstFrame || cut > m_lastFrame || (i > 0 && cut <= state.cuts[i - 1]))
            throw std::invalid_argument("CutDocument: cut " + std::to_string(cut) + " is out of order or outside frames "
                                        + std::to_string(m_firstFrame) + ".." + std::to_string(m_lastFrame));
    }
    const int segments = state.segmentCount();
    state.labels.resize(size_t(segments), state.labels.empty() ? 0 : state.labels.back());
    while (state.names.size() < segments)
        state.names.append(defaultName(state.labels[size_t(state.names.size())]));
    while (state.names.size() > segments)
        state.names.removeLast();
}

void CutDocument::setState(CutState state)
{
    normalise(state);
    if (state == m_state)
        return;
    emit aboutToChange(state.segmentCount());
    m_state = std::move(state);
    emit changed();
}

int CutDocument::clampCut(int cutIndex, int frame) const
{
    if (cutIndex < 0 || cutIndex >= int(m_state.cuts.size()))
        throw std::invalid_argument("CutDocument::clampCut: no such cut");
    const int low = cutIndex == 0 ? m_firstFrame + 1 : m_state.cuts[size_t(cutIndex - 1)] + 1;
    const int high = cutIndex + 1 == int(m_state.cuts.size()) ? m_lastFrame : m_state.cuts[size_t(cutIndex + 1)] - 1;
    return std::clamp(frame, low, std::max(low, high));
}

bool CutDocument::canInsertCut(int frame) const
{
    return frame > m_firstFrame && frame <= m_lastFrame
        && !std::binary_search(m_state.cuts.begin(), m_state.cuts.end(), frame);
}

QString CutDocument::defaultName(int label)
{
    QString letters;
    int n = std::max(0, label);
    do {
        letters.prepend(QChar('A' + n % 26));
        n = n / 26 - 1;
    } while (n >= 0);
    return tr("Motion %1").arg(letters);
}

} // namespace motioncuts
