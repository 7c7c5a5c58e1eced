// SPDX-License-Identifier: MIT
#pragma once

#include "core/graph/banded_matrix.h"

#include <vector>

namespace motioncuts {

/// Temporal contiguity for a per-frame clustering: segments are the runs of equal label.
struct ContiguousSegments {
    std::vector<int> cuts;   ///< first frame of each new run, strictly increasing, in (0, N)
    std::vector<int> labels; ///< cluster label per run (cuts.size() + 1), renumbered 0.. in order of first appearance

    /// Runs of `frameLabels` (one per frame of W); a run shorter than minSegmentFrames is
    /// merged into the adjacent run it is more strongly connected to (total W between them),
    /// shortest run first, and neighbouring runs that then share a label are joined, until no
    /// short run remains or a single run is left. Throws std::invalid_argument if
    /// frameLabels.size() != W.size() or minSegmentFrames < 1.
    static ContiguousSegments fromFrameLabels(const BandedMatrix& W, const std::vector<int>& frameLabels,
                                              int minSegmentFrames);
};

} // namespace motioncuts
