// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/ground_truth.h"

#include <Eigen/Core>

#include <vector>

namespace motioncuts {

/// Fraction in [0, 1] of ground-truth frames whose reported label is right after the optimal
/// one-to-one matching of reported labels to ground-truth classes (each distinct label string
/// is one class; Hungarian on the frame-overlap matrix). The reported segmentation is
/// `reportedCuts` (source frame numbers, first frame of each new segment, strictly increasing)
/// with `reportedLabels` per segment (cuts.size() + 1 values >= 0); segment 0 covers every
/// frame before the first cut. Only frames inside truth.segments count; NaN if there are none.
/// Throws std::invalid_argument on unsorted cuts, a label count mismatch or negative labels.
double frameAccuracy(const std::vector<int>& reportedCuts, const std::vector<int>& reportedLabels,
                     const GroundTruth& truth);

/// Adjusted Rand index (Hubert & Arabie 1985) between each ground-truth frame's reported
/// label and its truth behaviour, over the same frames and inputs as frameAccuracy(): 1 for
/// the same grouping (whatever the label numbers), about 0 for chance, negative below. It
/// rewards giving every walk the same label, which per-segment labels never do. NaN without
/// frames. Throws as frameAccuracy() does.
double adjustedRandIndex(const std::vector<int>& reportedCuts, const std::vector<int>& reportedLabels,
                         const GroundTruth& truth);

/// The adjusted Rand index of a contingency table (entry (l, c): frames with reported label l
/// and true class c), e.g. summed over several clips whose labels and classes are numbered
/// alike. NaN without frames.
double adjustedRandIndex(const Eigen::MatrixXd& contingency);

} // namespace motioncuts
