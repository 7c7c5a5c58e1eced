// SPDX-License-Identifier: MIT
#include "ui/add_cut_command.h"

#include "ui/cut_document.h"

#include <QCoreApplication>

namespace motioncuts {

AddCutCommand::AddCutCommand(CutDocument* document, int frame)
    : CutStateCommand(document)
{
    // Build the after state once, on a scratch copy of the rules in CutDocument::insertCut.
    m_document->insertCut(frame);
    m_after = m_document->state();
    m_document->setState(m_before);
    setText(QCoreApplication::translate("AddCutCommand", "Add cut at frame %1").arg(frame));
}

} // namespace motioncuts
