// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state_command.h"

namespace motioncuts {

/// Renames one segment's label.
class RenameSegmentCommand : public CutStateCommand {
public:
    RenameSegmentCommand(CutDocument* document, int segment, const QString& name);
};

} // namespace motioncuts
