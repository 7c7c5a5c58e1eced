// SPDX-License-Identifier: MIT
#include "ui/remove_cut_command.h"

#include "ui/cut_document.h"

#include <QCoreApplication>

namespace motioncuts {

RemoveCutCommand::RemoveCutCommand(CutDocument* document, int cutIndex)
    : m_document(document)
    , m_before(document->state())
    , m_after(document->withoutCut(cutIndex))
    , m_wasHandEdited(document->isHandEdited())
{
    setText(QCoreApplication::translate("RemoveCutCommand", "Delete cut at frame %1").arg(document->cuts()[size_t(cutIndex)]));
}

void RemoveCutCommand::redo()
{
    m_document->setState(m_after);
    m_document->setHandEdited(true);
}

void RemoveCutCommand::undo()
{
    m_document->setState(m_before);
    m_document->setHandEdited(m_wasHandEdited);
}

} // namespace motioncuts
