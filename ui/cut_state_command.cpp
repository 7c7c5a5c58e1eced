// SPDX-License-Identifier: MIT
#include "ui/cut_state_command.h"

#include "ui/cut_document.h"

namespace motioncuts {

CutStateCommand::CutStateCommand(CutDocument* document, bool handEditedAfter)
    : m_document(document)
    , m_before(document->state())
    , m_after(m_before)
    , m_runBefore(document->run())
    , m_runAfter(m_runBefore)
    , m_wasHandEdited(document->isHandEdited())
    , m_handEditedAfter(handEditedAfter)
{
}

void CutStateCommand::redo()
{
    m_document->setState(m_after);
    m_document->setRun(m_runAfter);
    m_document->setHandEdited(m_handEditedAfter);
}

void CutStateCommand::undo()
{
    m_document->setState(m_before);
    m_document->setRun(m_runBefore);
    m_document->setHandEdited(m_wasHandEdited);
}

} // namespace motioncuts
