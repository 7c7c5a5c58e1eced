// SPDX-License-Identifier: MIT
#include "ui/replace_cuts_command.h"

#include "ui/cut_document.h"

namespace motioncuts {

ReplaceCutsCommand::ReplaceCutsCommand(CutDocument* document, CutState after, bool automatic, const QString& text)
    : m_document(document)
    , m_before(document->state())
    , m_after(std::move(after))
    , m_wasHandEdited(document->isHandEdited())
    , m_automatic(automatic)
{
    setText(text);
}

void ReplaceCutsCommand::redo()
{
    m_document->setState(m_after);
    m_document->setHandEdited(!m_automatic);
}

void ReplaceCutsCommand::undo()
{
    m_document->setState(m_before);
    m_document->setHandEdited(m_wasHandEdited);
}

} // namespace motioncuts
