// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/ground_truth.h"

#include <Eigen/Core>

#include <vector>

namespace motioncuts {

/// Frames shared by each reported label and each ground-truth behaviour: entry (l, c) counts
/// the frames inside truth.segments that carry reported label l and truth class c (each
/// distinct truth label string is one class, numbered in order of first appearance). The
/// reported segmentation is `reportedCuts` (source frame numbers, first frame of each new
/// segment, strictly increasing) with `reportedLabels` per segment (cuts.size() + 1 values
/// >= 0); segment 0 covers every frame before the first cut.
/// Throws std::invalid_argument on unsorted cuts, a label count mismatch or negative labels.
Eigen::MatrixXd labelContingency(const std::vector<int>& reportedCuts, const std::vector<int>& reportedLabels,
                                 const GroundTruth& truth);

} // namespace motioncuts
