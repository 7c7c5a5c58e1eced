// SPDX-License-Identifier: MIT
#include "ui/move_cut_command.h"

#include "ui/cut_document.h"

#include <QCoreApplication>

namespace motioncuts {

MoveCutCommand::MoveCutCommand(CutDocument* document, int cutIndex, int oldFrame, int newFrame, bool mergeable, int gesture)
    : m_document(document)
    , m_cutIndex(cutIndex)
    , m_oldFrame(oldFrame)
    , m_newFrame(newFrame)
    , m_mergeable(mergeable)
    , m_gesture(gesture)
    , m_wasHandEdited(document->isHandEdited())
{
    updateText();
}

void MoveCutCommand::updateText()
{
    setText(QCoreApplication::translate("MoveCutCommand", "Move cut %1 to frame %2").arg(m_cutIndex + 1).arg(m_newFrame));
}

void MoveCutCommand::redo()
{
    m_document->moveCut(m_cutIndex, m_newFrame);
    m_document->setHandEdited(true);
}

void MoveCutCommand::undo()
{
    m_document->moveCut(m_cutIndex, m_oldFrame);
    m_document->setHandEdited(m_wasHandEdited);
}

bool MoveCutCommand::mergeWith(const QUndoCommand* other)
{
    const auto* move = static_cast<const MoveCutCommand*>(other);
    if (move->m_cutIndex != m_cutIndex || !move->m_mergeable || move->m_gesture != m_gesture)
        return false;
    m_newFrame = move->m_newFrame;
    updateText();
    if (m_newFrame == m_oldFrame) {
        // Back where it started: the stack drops this command without calling undo(), so
        // the flag this move set must be put back here.
        setObsolete(true);
        m_document->setHandEdited(m_wasHandEdited);
    }
    return true;
}

} // namespace motioncuts
