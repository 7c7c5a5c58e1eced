// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state_command.h"

namespace motioncuts {

/// Replaces all cuts with an automatic segmentation (or a loaded project). Undoing it brings
/// back the previous cuts, hand edits included, and the run shown with them. After redo the
/// document counts as not hand edited when `automatic` is true; `run` (when given) is the
/// result the cuts came from.
class ReplaceCutsCommand : public CutStateCommand {
public:
    ReplaceCutsCommand(CutDocument* document, CutState after, bool automatic, const QString& text,
                       std::shared_ptr<const SegmentationOutput> run = nullptr);
};

} // namespace motioncuts
