// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state_command.h"

namespace motioncuts {

/// Deletes one cut, joining the segments on either side (the earlier one's name is kept).
class RemoveCutCommand : public CutStateCommand {
public:
    RemoveCutCommand(CutDocument* document, int cutIndex);
};

} // namespace motioncuts
