// SPDX-License-Identifier: MIT
#include "ui/views/cut_drag_controller.h"

#include "ui/session/editor_session.h"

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
    m_session->moveCut(cutIndex, frame, m_gesture);
}

void CutDragController::finish(int cutIndex, int /*oldFrame*/, int newFrame)
{
    moveTo(cutIndex, newFrame);
    m_cut = -1;
}

} // namespace motioncuts
