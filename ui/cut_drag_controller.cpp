// SPDX-License-Identifier: MIT
#include "ui/cut_drag_controller.h"

#include "ui/cut_document.h"
#include "ui/move_cut_command.h"

#include <QUndoStack>

namespace motioncuts {

CutDragController::CutDragController(CutDocument* document, QUndoStack* undo, QObject* parent)
    : QObject(parent)
    , m_document(document)
    , m_undo(undo)
{
}

void CutDragController::begin(int cutIndex)
{
    m_cut = cutIndex;
    ++m_gesture; // 0 stays for keyboard nudges; every drag merges only with itself
}

void CutDragController::moveTo(int cutIndex, int frame)
{
    if (cutIndex < 0 || cutIndex >= int(m_document->cuts().size()))
        return;
    if (cutIndex != m_cut)
        begin(cutIndex);
    const int from = m_document->cuts()[size_t(cutIndex)];
    const int to = m_document->clampCut(cutIndex, frame);
    if (to != from)
        m_undo->push(new MoveCutCommand(m_document, cutIndex, from, to, /*mergeable=*/true, m_gesture));
}

void CutDragController::finish(int cutIndex, int /*oldFrame*/, int newFrame)
{
    moveTo(cutIndex, newFrame);
    m_cut = -1;
}

} // namespace motioncuts
