// SPDX-License-Identifier: MIT
#pragma once

#include "core/graph/banded_matrix.h"

#include <vector>

namespace motioncuts {

/// Multiway normalized cut of a labelling: sum over labels k of cut(A_k, V\A_k) / assoc(A_k, V),
/// where A_k = frames with label k. `labels` has one entry per frame (W.size()), values >= 0.
/// A class with assoc(A_k, V) = 0 contributes 0. O(N * bandwidth). Throws
/// std::invalid_argument on a size mismatch or a negative label.
double ncutValue(const BandedMatrix& W, const std::vector<int>& labels);

/// Ncut of the contiguous segmentation given by `cuts` (first frame of each new segment,
/// strictly increasing, in (0, N)): every run is its own A_k. Throws std::invalid_argument
/// on invalid cuts.
double contiguousNcutValue(const BandedMatrix& W, const std::vector<int>& cuts);

/// Per-frame labels of a contiguous segmentation: frame f gets segmentLabels[segment of f].
/// Throws std::invalid_argument on invalid cuts or segmentLabels.size() != cuts.size() + 1.
std::vector<int> frameLabelsFromCuts(int frameCount, const std::vector<int>& cuts,
                                     const std::vector<int>& segmentLabels);

} // namespace motioncuts
