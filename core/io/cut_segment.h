// SPDX-License-Identifier: MIT
#pragma once

#include <string>

namespace motioncuts {

/// One labelled stretch of a clip, in source frame numbers (the AMC file's own numbering,
/// usually from 1), both ends inclusive, at the clip's capture rate.
struct CutSegment {
    int firstFrame = 1;
    int lastFrame = 1;
    std::string label; ///< free text; may be empty

    bool operator==(const CutSegment&) const = default;
};

} // namespace motioncuts
