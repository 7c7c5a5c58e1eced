// SPDX-License-Identifier: MIT
#include "ui/replace_cuts_command.h"

#include "ui/cut_document.h"

namespace motioncuts {

ReplaceCutsCommand::ReplaceCutsCommand(CutDocument* document, CutState after, bool automatic, const QString& text,
                                       std::shared_ptr<const SegmentationOutput> run)
    : CutStateCommand(document, /*handEditedAfter=*/!automatic)
{
    m_after = std::move(after);
    if (run)
        m_runAfter = std::move(run);
    setText(text);
}

} // namespace motioncuts
