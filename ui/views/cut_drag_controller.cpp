// SPDX-License-Identifier: MIT
#include "ui/views/cut_drag_controller.h"

#include "core/skeleton/clip.h"
#include "ui/session/editor_session.h"
#include "ui/workers/segmentation_output.h"

#include <cmath>
#include <cstdlib>

namespace motioncuts {

CutDragController::CutDragController(EditorSession* session, QObject* parent)
    : QObject(parent)
    , m_session(session)
{
}

void CutDragController::begin(int cutIndex)
{
    m_cut = cutIndex;
    ++m_gesture; // 0 stays for single steps; every drag merges only with itself
}

void CutDragController::moveTo(int cutIndex, int frame)
{
    if (cutIndex != m_cut)
        begin(cutIndex);
    const auto run = m_session->lastOutput();
    if (m_snap && run && m_session->hasClip())
        frame = nearestDip(*run, frame, int(std::lround(0.5 * m_session->clip()->motion.fps)));
    m_session->moveCut(cutIndex, frame, m_gesture);
}

int CutDragController::nearestDip(const SegmentationOutput& run, int frame, int radiusFrames)
{
    // w(k, k+1) is the similarity across the step from working frame k to k+1: a low value
    // there puts the cut at working frame k+1.
    const size_t points = std::min(run.neighbourSimilarity.size(), run.workingFrameNumbers.size() - std::min<size_t>(1, run.workingFrameNumbers.size()));
    int best = frame;
    float lowest = 0.0f;
    bool found = false;
    for (size_t k = 0; k < points; ++k) {
        const int cut = run.workingFrameNumbers[k + 1];
        if (std::abs(cut - frame) > radiusFrames)
            continue;
        if (!found || run.neighbourSimilarity[k] < lowest) {
            lowest = run.neighbourSimilarity[k];
            best = cut;
            found = true;
        }
    }
    return best;
}

void CutDragController::finish(int cutIndex, int /*oldFrame*/, int newFrame)
{
    moveTo(cutIndex, newFrame);
    m_cut = -1;
}

} // namespace motioncuts
