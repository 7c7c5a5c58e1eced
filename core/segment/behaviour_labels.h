// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include <vector>

namespace motioncuts {

/// Settings of behaviourLabels().
struct BehaviourLabelParams {
    /// Number of behaviours; 0 = chosen from the data (merges stop at mergeThreshold).
    int behaviours = 0;
    /// Largest average-linkage distance (squared MMD, in [0, 2]) at which two groups of
    /// segments are still one behaviour (chosen on splices of single-behaviour clips:
    /// evaluate-splices).
    double mergeThreshold = 0.1;
    /// Frames per segment the distances use, evenly spaced (bounds the cost on long segments).
    int framesPerSegment = 96;
};

/// Groups contiguous segments into behaviours, so that the three walks of a take get one
/// label. `X` holds one feature row per frame (N x D); `cuts` are the segments' first rows
/// (strictly increasing, in (0, N)). Two segments are alike when their frames are alike as
/// distributions: the squared maximum mean discrepancy with a Gaussian kernel whose width
/// is the median distance between the sampled frames. Segments are then merged by average
/// linkage until params.behaviours remain or no pair is closer than params.mergeThreshold.
/// Returns one label per segment (cuts.size() + 1), numbered 0.. in order of first
/// appearance. Throws std::invalid_argument on bad cuts or parameters.
std::vector<int> behaviourLabels(const Eigen::MatrixXd& X, const std::vector<int>& cuts, const BehaviourLabelParams& params = {});

/// One segment for groupSegments: rows [firstRow, endRow) of `*features` (not owned).
struct SegmentRows {
    const Eigen::MatrixXd* features = nullptr;
    int firstRow = 0;
    int endRow = 0;
};

/// The grouping behind behaviourLabels, for segments that may lie in different feature
/// matrices (several clips): the same sampling, kernel width (median over all sampled frames
/// of all segments), MMD^2 and average linkage. The matrices must have the same columns with
/// the same meaning (clips of one skeleton layout, one feature set). behaviourLabels(X, cuts)
/// is groupSegments of X's segments. Returns one label per segment, 0.. in order of first
/// appearance. Throws std::invalid_argument on empty or out-of-range rows, matrices of
/// different widths, or bad parameters.
std::vector<int> groupSegments(const std::vector<SegmentRows>& segments, const BehaviourLabelParams& params = {});

} // namespace motioncuts
