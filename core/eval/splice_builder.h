// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/ground_truth.h"
#include "core/skeleton/clip.h"

#include <string>
#include <vector>

namespace motioncuts {

/// How clips are joined into a splice.
struct SpliceOptions {
    /// Length of the blend between one clip's end and the next clip's start, seconds at the
    /// clips' rate. The two clips overlap by this much, so every junction shortens the
    /// splice by round(crossFadeSeconds * fps) frames. 0 = butt joint (a pose jump).
    double crossFadeSeconds = 0.5;
    /// Move and turn each next clip so that its root (x, z) and heading continue from where
    /// the previous one is at the middle of the blend.
    bool alignRoot = true;
};

/// A long clip made of several clips of one skeleton, with the junctions as known cuts.
struct Splice {
    Clip clip;                      ///< frames numbered from 1, at the parts' rate
    std::vector<int> cutFrames;     ///< source frame number of the first frame of each new part (middle of each blend)
    std::vector<std::string> partNames; ///< the parts' AMC file stems, in order
    std::vector<int> partFrameCounts;   ///< frames of each part before blending

    /// The junctions as a ground truth: one segment per part, each cut's window [frame, frame].
    GroundTruth groundTruth() const;
};

/// Concatenates clips of ONE subject into a Splice that does not jump in pose at the
/// junctions: the next clip's root position (x, z) and heading are aligned to the previous
/// clip's, then every channel is cross-faded over SpliceOptions::crossFadeSeconds (rotation
/// dofs along the shortest angular difference, the root rotation by quaternion slerp,
/// translations and lengths linearly) with a smoothstep weight.
class SpliceBuilder {
public:
    /// Throws std::invalid_argument when `clips` is empty, the clips differ in channel
    /// count, frame rate or angle unit, or a clip is not longer than the blend.
    static Splice build(const std::vector<Clip>& clips, const SpliceOptions& options = {});
};

} // namespace motioncuts
