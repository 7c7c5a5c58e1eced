// SPDX-License-Identifier: MIT
#pragma once

#include "core/features/feature_set.h"
#include "core/segment/method.h"

#include <cstddef>

namespace motioncuts {

/// Everything that decides a segmentation. Times are in working frames unless named
/// *Seconds; the working rate is `workingFps` (the paper: 30 fps from 120 fps sources).
struct SegmentationParams {
    Method method = Method::Exact;
    FeatureSet featureSet = FeatureSet::Windowed;
    double workingFps = 30.0;        ///< frames per second the clip is resampled to
    double sigmaFrames = 300.0;      ///< temporal proximity sigma, in working frames (10 s at 30 fps: chosen on splices)
    int k = 7;                       ///< number of segments
    bool autoSigma = false;          ///< choose sigma from the data (sigmaFrames ignored)
    bool autoK = false;              ///< choose K from the data (k ignored)
    double minSegmentSeconds = 1.0;  ///< shortest segment the ncut solvers may report
    double featureWindowSeconds = 1.0; ///< FeatureSet::Windowed: width of the mean/spread window (chosen on splices: evaluate-splices)
    /// FeatureSet::Windowed with an ncut method: re-place the cuts, each within one window of
    /// where the windowed graph put it, by the exact Ncut on the graph of the same features
    /// over half the window (same sigma). The window tells the behaviours apart but blurs
    /// each boundary over its width; the shorter one places it. Chosen on the splices (seeds 7
    /// and 11, 200 per data set): F1 at 0.5 s 87.0 / 86.4 against 85.2 / 82.9 unrefined and
    /// 79.8 / 77.7 when the per-frame joint rotations re-placed the cuts; at 1 s 90.1 / 89.3,
    /// 90.7 / 89.7 and 85.2 / 83.5. Unrefined, 86_09 falls to 75 with the true K.
    bool refineCuts = true;
    /// Ncut methods: segments of one behaviour get one label (behaviourLabels on the features
    /// the graph was built from). 0 = the number of behaviours is chosen from the data.
    int behaviours = 0;
    /// Bytes a run may use (features, frame similarities, the graph W and the solver's tables,
    /// estimated before allocating; see memory_estimate.h). A run above it is refused with
    /// std::invalid_argument instead of swapping the machine. Default 2 GiB.
    std::size_t memoryBudgetBytes = std::size_t(2) << 30;

    double sigmaSeconds() const { return sigmaFrames / workingFps; }
    bool operator==(const SegmentationParams&) const = default;
};

} // namespace motioncuts
