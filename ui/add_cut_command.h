// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state_command.h"

namespace motioncuts {

/// Adds a cut at a source frame; the new segment inherits the split segment's label and name.
class AddCutCommand : public CutStateCommand {
public:
    AddCutCommand(CutDocument* document, int frame);
};

} // namespace motioncuts
