// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state_command.h"

namespace motioncuts {

/// Replaces all cuts with an automatic segmentation (or a loaded project). Undoing it brings
/// back the previous cuts, hand edits included. After redo the document counts as not hand
/// edited when `automatic` is true.
class ReplaceCutsCommand : public CutStateCommand {
public:
    ReplaceCutsCommand(CutDocument* document, CutState after, bool automatic, const QString& text);
};

} // namespace motioncuts
