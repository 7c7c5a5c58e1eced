// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_result.h"
#include "core/features/feature_matrix.h"
#include "core/graph/banded_matrix.h"
#include "core/progress.h"
#include "core/skeleton/clip.h"

#include <memory>
#include <mutex>
#include <vector>

namespace motioncuts {

/// Runs the whole pipeline on one clip and caches each stage, so that a sigma change
/// reuses the features (and the frame similarities while the band stays the same, e.g. a
/// band covering the whole clip), and a K change reuses the graph W. Results never depend
/// on what is cached: a run equals the same run on a fresh engine.
/// Thread-safe: calls are serialised internally; run it from one worker thread.
class SegmentationEngine {
public:
    /// What the engine keeps between runs.
    enum class Caching {
        /// Every stage (features, frame similarities grown for larger sigmas, recent graphs):
        /// for the editor, where sigma and K change while the clip stays.
        Interactive,
        /// Only what a run with other K reuses (features, W): frame similarities are turned
        /// into W in place and not kept. For one run per clip (CLI, batch): one N x band
        /// matrix less alive at the peak.
        OneShot,
    };

    explicit SegmentationEngine(std::shared_ptr<const Clip> clip, Caching caching = Caching::Interactive);
    ~SegmentationEngine();

    const Clip& clip() const { return *m_clip; }

    /// Segments the clip. Throws std::invalid_argument on impossible params (k < 1,
    /// sigma <= 0, fps <= 0); a cancelled run returns status Cancelled.
    SegmentationResult run(const SegmentationParams& params, const ProgressCallback& progress = {});

    /// Features at the params' working rate and feature set (cached).
    std::shared_ptr<const FeatureMatrix> features(const SegmentationParams& params, const ProgressCallback& progress = {});

    /// The motion similarity graph W for these params (cached; sigma as given, not auto).
    std::shared_ptr<const BandedMatrix> graph(const SegmentationParams& params, const ProgressCallback& progress = {});

    /// w(i, i+1) for every working frame i (size frames-1): the paper's Fig. 8(A) curve.
    std::vector<float> neighbourSimilarity(const SegmentationParams& params);

    /// Source frame number of each working frame.
    std::vector<int> workingFrameNumbers(const SegmentationParams& params);

    /// Which graph a stage belongs to: the one the params describe, or the half-window graph
    /// that refines its cuts (SegmentationParams::refineCuts).
    enum class Purpose { Segmentation, Refinement };

private:
    std::shared_ptr<const FeatureMatrix> featuresFor(Purpose purpose, const SegmentationParams& params,
                                                     const ProgressCallback& progress);
    std::shared_ptr<const BandedMatrix> graphFor(Purpose purpose, const SegmentationParams& params,
                                                 const ProgressCallback& progress);
    /// Both windowed sets a refined run needs, from one pass of kinematics, unless either is
    /// cached already (featuresFor then makes the other alone).
    void makeRefinedRunsFeatures(const SegmentationParams& params, const ProgressCallback& progress);
    /// Throws when the features of these params alone would not fit the memory budget.
    void requireFeaturesFit(const SegmentationParams& params) const;

    struct Cache;
    std::shared_ptr<const Clip> m_clip;
    Caching m_caching;
    std::unique_ptr<Cache> m_cache;
    std::recursive_mutex m_mutex;
};

} // namespace motioncuts
