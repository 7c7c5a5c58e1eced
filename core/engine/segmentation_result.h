// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "core/segment/segmentation.h"

#include <string>
#include <vector>

namespace motioncuts {

/// A segmentation mapped back to the clip's own (source) frame numbers.
struct SegmentationResult {
    SegmentationParams params;   ///< as used: automatic sigma/K filled in
    std::vector<int> cuts;       ///< source frame number of the first frame of each new segment
    std::vector<int> labels;     ///< cluster label per segment (cuts.size() + 1)
    double ncutValue = 0.0;      ///< Ncut of the partition on the graph W of these params
    SegmentationStatus status = SegmentationStatus::Ok;
    std::vector<std::string> warnings;
    double seconds = 0.0;        ///< wall time of the run

    int segmentCount() const { return int(cuts.size()) + 1; }
};

} // namespace motioncuts
