// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "core/progress.h"
#include "core/segment/behaviour_labels.h"
#include "core/skeleton/clip.h"

#include <Eigen/Core>

#include <memory>
#include <string>
#include <vector>

namespace motioncuts {

/// Behaviours across the clips of a library: segments of different clips that do the same
/// thing get the same library-wide label, with behaviourLabels' criterion (squared MMD
/// between the segments' feature samples, average linkage, mergeThreshold).
class LibraryBehaviours {
public:
    /// One clip's segments, for group().
    struct ClipSegments {
        /// Feature rows, one per working frame; several clips may share one matrix (rows
        /// firstRow..endRow are this clip's). Clips of one layout must have comparable columns:
        /// the same meaning and the same normalisation (groupClips computes them together).
        std::shared_ptr<const Eigen::MatrixXd> features;
        std::vector<int> cuts;  ///< first row of each new segment, increasing, in (firstRow, endRow)
        /// Clips of different layouts are grouped apart (layoutOf, plus what else decides the
        /// features' meaning).
        std::string layout;
        int firstRow = 0; ///< the clip's first row in `features`
        int endRow = -1;  ///< one past its last row; -1: features->rows()
    };

    /// Labels per clip and segment (labels[c].size() == clips[c].cuts.size() + 1). Clips of one
    /// layout are grouped together by groupSegments; each layout gets its own range of labels,
    /// layouts numbered in order of their first clip, labels within one in order of first
    /// appearance. So that the distances stay affordable on a large library (they are
    /// samples^2), each segment contributes at most max(8, maxSamples / segments of its layout)
    /// frames when that is fewer than params.framesPerSegment; a library the size of one clip
    /// uses exactly behaviourLabels' samples. Throws std::invalid_argument on bad cuts or
    /// parameters, or one layout with feature matrices of different widths.
    static std::vector<std::vector<int>> group(const std::vector<ClipSegments>& clips, const BehaviourLabelParams& params = {},
                                               int maxSamples = 3000);

    /// group() from clips and their cuts in source frame numbers (LibraryClipState::cuts),
    /// with the features `params` describe. The features standardise every column over the
    /// clip they are computed on (FeatureExtractor), so clips of one layout are joined end to
    /// end (at the first clip's rate; others resampled by interpolatedMotion) and their
    /// features computed once: every clip is then measured on the same scale. The join is read
    /// with the first clip's skeleton: clips of one layout from different subjects (other bone
    /// lengths or Acclaim axes) are measured approximately. Rows within half
    /// a feature window of a join (which mixes two clips) are left out of the samples where the
    /// segment is long enough. A layout of one clip gets exactly the features its segmentation
    /// used (SegmentationEngine::features). Memory grows with the total duration of a layout's
    /// clips (one feature matrix). Reports progress in [0, 1]; throws OperationCancelled when
    /// it returns false.
    static std::vector<std::vector<int>> groupClips(const std::vector<std::shared_ptr<const Clip>>& clips,
                                                    const std::vector<std::vector<int>>& sourceCuts,
                                                    const SegmentationParams& params,
                                                    const BehaviourLabelParams& labelParams = {},
                                                    const ProgressCallback& progress = {});

    /// What makes two skeletons' features comparable: the joints' names and channels, in order.
    static std::string layoutOf(const Skeleton& skeleton);
};

} // namespace motioncuts
