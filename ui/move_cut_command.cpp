// SPDX-License-Identifier: MIT
#include "ui/move_cut_command.h"

#include "ui/cut_document.h"

#include <QCoreApplication>

namespace motioncuts {

MoveCutCommand::MoveCutCommand(CutDocument* document, int cutIndex, int oldFrame, int newFrame, bool mergeable)
    : m_document(document)
    , m_cutIndex(cutIndex)
    , m_oldFrame(oldFrame)
    , m_newFrame(newFrame)
    , m_mergeable(mergeable)
    , m_wasHandEdited(document->isHandEdited())
{
    setText(QCoreApplication::translate("MoveCutCommand", "Move cut %1 to frame %2").arg(cutIndex + 1).arg(newFrame));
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
    if (move->m_cutIndex != m_cutIndex || !move->m_mergeable)
        return false;
    m_newFrame = move->m_newFrame;
    setText(QCoreApplication::translate("MoveCutCommand", "Move cut %1 to frame %2").arg(m_cutIndex + 1).arg(m_newFrame));
    return true;
}

} // namespace motioncuts
