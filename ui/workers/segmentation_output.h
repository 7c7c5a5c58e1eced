// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_result.h"
#include "core/graph/banded_matrix.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace motioncuts {

/// Everything one worker job hands to the views: the segmentation and the data the plot and
/// heatmap draw. Frame numbers are source frame numbers.
struct SegmentationOutput {
    std::uint64_t jobId = 0;
    SegmentationResult result;
    std::shared_ptr<const BandedMatrix> graph;  ///< W at the working rate, shared with the engine cache
    std::vector<float> neighbourSimilarity;     ///< w(i, i+1) per working frame
    std::vector<int> workingFrameNumbers;       ///< source frame number of each working frame
};

/// `run` without its W (`run` itself when it has none or is null): what an undo step keeps.
inline std::shared_ptr<const SegmentationOutput> withoutGraph(const std::shared_ptr<const SegmentationOutput>& run)
{
    if (!run || !run->graph)
        return run;
    auto copy = std::make_shared<SegmentationOutput>(*run);
    copy->graph.reset();
    return copy;
}

} // namespace motioncuts
