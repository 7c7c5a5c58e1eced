// SPDX-License-Identifier: MIT
#pragma once

#include "ui/cut_state_command.h"

namespace motioncuts {

/// Merges segments firstSegment..lastSegment (inclusive) into one that keeps the first one's name.
class MergeSegmentsCommand : public CutStateCommand {
public:
    MergeSegmentsCommand(CutDocument* document, int firstSegment, int lastSegment);
};

} // namespace motioncuts
