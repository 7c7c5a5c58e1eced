// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

namespace motioncuts {

/// One human-labelled behaviour: source frames (numbered as in the AMC file, 1-based),
/// inclusive on both ends, at GroundTruth::fps.
struct GroundTruthSegment {
    int firstFrame = 0;
    int lastFrame = 0;
    std::string label;
};

/// A boundary between two labelled segments.
/// `frame` is the first frame of the new segment (ACA: b + 1). The transition window is on the
/// same scale, i.e. as candidate first frames of the new segment: [a + 1, c + 1] for a file row
/// `label a b c`, so a = b = c gives the window [frame, frame]. Rows that are not monotone in
/// the original are widened to contain `frame` and clamped so the window stays inside the two
/// segments it separates (see GroundTruthReader).
struct GroundTruthCut {
    int frame = 0;
    int windowFirst = 0;
    int windowLast = 0;
};

/// Human segmentation of one trial.
struct GroundTruth {
    std::string trial;       ///< e.g. "86_01"
    double fps = 120.0;      ///< rate of all frame numbers here
    int frameCount = 0;      ///< frames in the trial
    std::vector<GroundTruthSegment> segments; ///< contiguous, in time order
    std::vector<GroundTruthCut> cuts;         ///< segments.size() - 1 boundaries, increasing
};

} // namespace motioncuts
