// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "core/progress.h"

#include <string>
#include <vector>

namespace motioncuts {

class SegmentationEngine;

/// Automatic sigma and K, and the evidence behind them.
struct ParameterSuggestion {
    double sigmaFrames = 0.0;          ///< working frames
    int k = 1;
    std::vector<double> ncutPerK;      ///< optimal contiguous Ncut for K = 1..maxK (index K-1)
    std::vector<double> separationPerK; ///< least separation between adjacent segments for each K
    std::string rationale;             ///< one line for logs and the UI
};

/// Proposes sigma and K for `params` (its method, features and rate are kept).
///
/// K: the largest K whose optimal contiguous segmentation has every pair of neighbouring
/// segments clearly different, i.e. the frame similarity across their boundary region is
/// well below the similarity within each of them (see separation()). Ncut alone cannot pick
/// K: its optimum grows smoothly with K.
/// sigma: the candidate (2 to 12 s) whose automatic segmentation is most stable when sigma
/// moves to its neighbours.
ParameterSuggestion suggestParameters(SegmentationEngine& engine, const SegmentationParams& params,
                                      const ProgressCallback& progress = {});

} // namespace motioncuts
