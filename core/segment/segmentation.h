// SPDX-License-Identifier: MIT
#pragma once

#include <string>
#include <vector>

namespace motioncuts {

/// Numerical outcome of a segmenter. Bad arguments throw std::invalid_argument instead.
enum class SegmentationStatus {
    Ok,
    NotConverged, ///< an iterative solver stopped early; the result is its best estimate
    Cancelled,    ///< the progress callback returned false; the result is empty
    Degenerate,   ///< input without structure (e.g. all frames identical); result is trivial
};

const char* statusName(SegmentationStatus status);

/// Output of every segmenter (ncut solvers and baselines alike), in the frame indices of
/// its input (0-based working frames).
struct Segmentation {
    std::vector<int> cuts;   ///< first frame of each new segment, strictly increasing, all > 0
    std::vector<int> labels; ///< one cluster label per segment (cuts.size() + 1), from 0
    double ncutValue = 0.0;  ///< sum_k cut(A_k, V\A_k) / assoc(A_k, V) on the graph used; NaN for baselines without a graph
    SegmentationStatus status = SegmentationStatus::Ok;
    std::vector<std::string> warnings;
};

} // namespace motioncuts
