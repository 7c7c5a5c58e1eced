// SPDX-License-Identifier: MIT
#pragma once

#include "core/graph/banded_matrix.h"
#include "core/progress.h"
#include "core/segment/segmentation.h"

#include <utility>
#include <vector>

namespace motioncuts {

struct ExactNcutParams {
    /// What the DP minimises over contiguous partitions {A_k}. Every option is solved exactly.
    enum class Objective {
        /// sum_k cut(A_k) / vol(A_k): the paper's normalized cut. Under a graph of constant
        /// feature similarity it costs about sigma / |A_k| per segment, so it prefers balanced
        /// sizes.
        NormalizedCut,
        /// sum_k cut(A_k) / cut0(A_k), cut0 = the same run's cut in the stationary null graph
        /// W0(i, j) = m(|i - j|), m(d) = mean of W over its d-th diagonal (the temporal kernel
        /// times the average similarity at lag d, taken from W itself). Each segment costs the
        /// ratio of its boundary weight to what a featureless clip would give: 1 per segment
        /// under the null whatever the sizes, so no preference for balanced segments.
        NullNormalizedCut,
        /// sum_k [ cut(A_k) - cut0(A_k) ] with the null graph above: minus the modularity of
        /// the partition against that null. Between runs of at least the bandwidth each
        /// boundary c costs 2 (cross(c) - cross0(c)), independent of the two segments' sizes;
        /// 0 for every partition under the null.
        ExcessCut,
        /// sum_k [ sum_{i in A_k} W_ii - assoc(A_k, A_k) / |A_k| ]: contiguous kernel k-means
        /// (within-segment scatter in W's feature space).
        KernelKMeans,
    };
    Objective objective = Objective::NormalizedCut;
    int minSegmentFrames = 1; ///< shortest segment allowed, working frames (>= 1)
    /// Longest segment allowed, working frames; 0 = unlimited. A positive value restricts the
    /// search to segmentations whose segments are all at most this long: the result is the
    /// exact optimum of that restricted problem, NOT necessarily of the unrestricted one. It
    /// makes the DP O(K * N * maxSegmentFrames) instead of O(K * N^2) in the worst case.
    int maxSegmentFrames = 0;
    /// Allowed positions of each cut, inclusive [first, last] in working frames; empty = anywhere.
    /// When set it must hold K - 1 windows: cut c (the first frame of segment c + 1) is searched
    /// in cutWindows[c] only, and the result is the exact optimum of that restricted problem
    /// (used to refine cuts found on another graph). Only the K-segment optimum is then reported:
    /// optimalNcutPerK for k' < K is +inf.
    std::vector<std::pair<int, int>> cutWindows;
};

/// Optimal contiguous segmentations for every number of segments up to K.
struct ExactNcutSolution {
    Segmentation segmentation;              ///< the K-segment optimum (labels 0..K-1, one per segment)
    /// [k'-1] = optimal objective value (the Ncut for Objective::NormalizedCut) with k' segments,
    /// k' = 1..K (+inf if infeasible)
    std::vector<double> optimalNcutPerK;
    std::vector<std::vector<int>> cutsPerK; ///< [k'-1] = cuts of that optimum (empty if infeasible)
};

/// Globally optimal K-way normalized cut among partitions into contiguous runs of frames:
/// minimises sum_k cut(A_k, V\A_k) / assoc(A_k, V) exactly by dynamic programming over cut
/// positions.
///
/// For a run A = [s, e): assoc(A, V) = D[e] - D[s] (prefix sums of degrees), and
///   cut(A, V\A) = cross(s) + cross(e) - 2 J(s, e),
/// where cross(c) is the weight of edges (i < c <= j) and J(s, e) that of edges (i < s, j >= e),
/// which vanishes once e - s >= bandwidth. Long runs therefore cost O(1) from 1-D tables;
/// short runs (e - s < bandwidth) use the within-run weight, kept for the current end e in a
/// sliding window updated in O(bandwidth) per e. The DP loops over e outermost and all K layers
/// inside, so that window is shared by the layers. Long runs are scanned in blocks of 64 start
/// positions with a valid lower bound (min F over the block + (min cross + cross(e)) / max vol),
/// skipping blocks that cannot beat the best candidate, and the same bound over super-blocks
/// of 64 blocks first skips 4,096 starts at once (an hour of capture: 1,700 blocks per end and
/// layer otherwise): pruning never changes the optimum.
/// Short runs are scanned in the same blocks, bounded by min F + min short-run cost (the
/// short-run costs are computed once per e for all layers). Reads W twice, row-major.
/// Memory O(K * N); time O(K * N * bandwidth) plus the unpruned part of O(K * N^2).
/// ExactNcutParams::objective selects another per-segment cost from the same prefix tables;
/// NullNormalizedCut and ExcessCut keep the block pruning (with their own valid bounds), KernelKMeans scans
/// every start (O(K * N^2)).
class ExactNcut {
public:
    /// K-segment optimum on W (N working frames). cuts in W's frame indices; ncutValue is the
    /// optimal objective value (for NormalizedCut the Ncut, 0 for K = 1). Status Cancelled (empty result) if `progress` returned false.
    /// Throws std::invalid_argument when K < 1, K * minSegmentFrames > N, minSegmentFrames < 1,
    /// maxSegmentFrames < 0, 0 < maxSegmentFrames < minSegmentFrames, K * maxSegmentFrames < N,
    /// or cutWindows of the wrong count, out of (0, N) or with first > last.
    static Segmentation segment(const BandedMatrix& W, int k, const ExactNcutParams& params = {},
                                const ProgressCallback& progress = {});

    /// As segment(), plus the optimum for every k' <= K (for automatic K selection).
    static ExactNcutSolution solve(const BandedMatrix& W, int k, const ExactNcutParams& params = {},
                                   const ProgressCallback& progress = {});
};

} // namespace motioncuts
