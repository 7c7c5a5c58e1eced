// SPDX-License-Identifier: MIT
#include "ui/remove_cut_command.h"

#include "ui/cut_document.h"

#include <QCoreApplication>

namespace motioncuts {

RemoveCutCommand::RemoveCutCommand(CutDocument* document, int cutIndex)
    : CutStateCommand(document)
{
    m_after = document->withoutCut(cutIndex);
    setText(QCoreApplication::translate("RemoveCutCommand", "Delete cut at frame %1").arg(document->cuts()[size_t(cutIndex)]));
}

} // namespace motioncuts
