// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/skeleton.h"

#include <span>
#include <string>
#include <vector>

namespace motioncuts {

/// Raw AMC channel values: one row per frame, channels laid out in bone order and each
/// bone's dofs in its ASF order (Skeleton::channelOffsets()). Values are exactly as read
/// (file length units; angles in degrees unless `anglesInDegrees` is false).
struct Motion {
    int firstFrame = 1;          ///< source frame number of row 0 (CMU clips may start at 700)
    double fps = 120.0;          ///< frames per second; not stored in AMC files
    bool anglesInDegrees = true; ///< :DEGREES (default) or :RADIANS
    int channelCount = 0;
    std::vector<double> values;  ///< frameCount() * channelCount, row-major
    std::vector<std::string> headerLines; ///< leading comment lines ('#...'), kept for export

    int frameCount() const { return channelCount > 0 ? int(values.size() / size_t(channelCount)) : 0; }
    std::span<const double> frame(int row) const {
        return {values.data() + size_t(row) * size_t(channelCount), size_t(channelCount)};
    }
    /// Source frame number of row `row`.
    int frameNumber(int row) const { return firstFrame + row; }
    double durationSeconds() const { return frameCount() / fps; }
};

/// A skeleton and its motion, with where they came from.
struct Clip {
    Skeleton skeleton;
    Motion motion;
    std::string asfPath;
    std::string amcPath;
};

} // namespace motioncuts
