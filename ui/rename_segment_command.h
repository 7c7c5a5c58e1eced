// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state_command.h"

namespace motioncuts {

/// Renames a segment's behaviour: every segment that carries its label (the segmentation's
/// behaviour grouping, or the label an edit gave it) takes the new name, in one undo step.
class RenameSegmentCommand : public CutStateCommand {
public:
    RenameSegmentCommand(CutDocument* document, int segment, const QString& name);
};

} // namespace motioncuts
