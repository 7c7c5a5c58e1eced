// SPDX-License-Identifier: MIT
#pragma once

#include "core/skeleton/skeleton.h"

#include <span>
#include <string>
#include <vector>

namespace motioncuts {

/// Raw channel values: one row per frame, channels laid out in joint order and each joint's
/// channels in its file order (Skeleton::channelOffsets()). Values are exactly as read (file
/// length units; angles in degrees unless `anglesInDegrees` is false).
struct Motion {
    int firstFrame = 1;          ///< source frame number of row 0 (CMU AMC clips may start at 700; BVH: 1)
    double fps = 120.0;          ///< frames per second (BVH `Frame Time`; not stored in AMC files)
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

/// The file format a clip was read from.
enum class ClipFormat { Acclaim, Bvh };

/// A skeleton and its motion, with where they came from.
struct Clip {
    Skeleton skeleton;
    Motion motion;
    ClipFormat format = ClipFormat::Acclaim;
    std::string skeletonPath; ///< the ASF of an Acclaim clip; empty for a BVH clip (one file)
    std::string motionPath;   ///< the AMC or BVH file
};

} // namespace motioncuts
