// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "core/features/feature_set.h"
#include "core/segment/method.h"
#include "core/skeleton/clip.h"

#include <cstddef>
#include <string>

namespace motioncuts {

/// Entries of the temporal proximity t = exp(-|i-j|/sigma) below this are dropped from W
/// (see MotionSimilarityGraph::bandFor); shared by the engine and its memory estimate.
inline constexpr double kGraphTemporalTolerance = 1e-4;

/// Whether a run keeps the frame similarity w next to the graph W built from it.
enum class SimilarityUse {
    /// w stays (an interactive engine: a sigma change rebuilds only W): two N x band matrices.
    Kept,
    /// W is built in w's place (one run per clip, or a clip too long to keep both): one.
    TurnedIntoGraph,
};

/// Approximate peak memory of one SegmentationEngine::run from an empty cache, by stage,
/// in bytes. An upper estimate of the large buffers (the N-proportional ones), not a count
/// of every allocation; small constant overheads are left out.
struct MemoryEstimate {
    int workingFrames = 0;        ///< N, frames at the working rate
    int band = 0;                 ///< W's band: largest |i - j| kept, working frames
    int featureColumns = 0;       ///< raw feature columns before standardising/reduction
    std::size_t featureBytes = 0;    ///< transient peak while extracting features
    std::size_t featureKeptBytes = 0; ///< the feature matrix kept in the cache afterwards
    std::size_t similarityBytes = 0; ///< FrameSimilarity band N x (band + 1) floats plus its work blocks
    std::size_t graphBytes = 0;      ///< W, N x (band + 1) floats (0 when built in w's place)
    std::size_t solverBytes = 0;     ///< DP tables / Lanczos basis / baseline work arrays
    /// Cut refinement (SegmentationParams::refineCuts): the half-window features, their frame
    /// similarity and their W, kept next to the windowed ones.
    std::size_t refinementBytes = 0;

    /// max(feature extraction, kept features + similarity + W + solver + refinement).
    std::size_t totalBytes() const;
};

/// Estimate for N working frames with `featureColumns` raw feature columns of `set` (the
/// windowed set: the joint-angle columns it summarises) from a skeleton of `joints` bones,
/// a W band of `band` frames (clipped to N - 1), the given method and K. Cheap: no
/// allocation. Throws std::invalid_argument on negatives.
MemoryEstimate estimateMemory(int workingFrames, int featureColumns, FeatureSet set, int band, Method method, int k,
                              int joints = 0, SimilarityUse similarity = SimilarityUse::Kept);

/// Estimate for running `params` on `clip`, before anything is computed: N from the clip's
/// length and the working rate, feature columns from the skeleton, the band from sigma
/// (automatic sigma: the largest candidate suggestParameters would try), K (automatic K:
/// the largest K it searches). Does not validate params beyond what it needs.
MemoryEstimate estimateSegmentationMemory(const Clip& clip, const SegmentationParams& params,
                                          SimilarityUse similarity = SimilarityUse::Kept);

/// "1.2 GB", "350 MB", "12 kB" (powers of 1024).
std::string formatBytes(std::size_t bytes);

/// Throws std::invalid_argument when estimate.totalBytes() exceeds `budgetBytes`, with a
/// message naming the size, N, the band and what to change.
void requireWithinBudget(const MemoryEstimate& estimate, std::size_t budgetBytes);

} // namespace motioncuts
