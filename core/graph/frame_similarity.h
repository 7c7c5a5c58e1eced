// SPDX-License-Identifier: MIT
#pragma once

#include "core/graph/banded_matrix.h"
#include "core/progress.h"

#include <Eigen/Core>

#include <optional>
#include <vector>

namespace motioncuts {

/// How the Gaussian frame similarity w(i, j) chooses its bandwidth.
struct FrameSimilarityParams {
    enum class Kernel {
        Global, ///< one bandwidth h: w = exp(-d^2 / (2 h^2))
        Local,  ///< self-tuning (Zelnik-Manor & Perona 2004): w = exp(-d^2 / (2 h_i h_j))
    };

    /// Global bandwidth h in feature units. Unset: the median of the pairwise distances
    /// ||f_i - f_j|| over 1 <= |i-j| <= maxOffset (sampled), times bandwidthScale.
    /// When set it is used as given (bandwidthScale is ignored).
    std::optional<double> bandwidth;
    double bandwidthScale = 1.0; ///< multiplies the data-derived bandwidth(s) (> 0)
    Kernel kernel = Kernel::Global;
    /// Local kernel only: h_i is the distance from frame i to its localNeighbour-th nearest
    /// frame among those within maxOffset of it (times bandwidthScale).
    int localNeighbour = 7;
};

/// Gaussian similarity w(i, j) between the feature rows of every pair of frames at most
/// `maxOffset` working frames apart, cached so that a sigma change only re-weights it
/// (see MotionSimilarityGraph). w(i, i) = 1 and 0 <= w <= 1.
struct FrameSimilarity {
    BandedMatrix w;                 ///< band of width maxOffset() (clipped to N-1), float
    double bandwidth = 0.0;         ///< h used (Local kernel: the median of the h_i)
    std::vector<double> localScales; ///< h_i per frame for the Local kernel, empty for Global

    int frameCount() const { return w.size(); }
    int maxOffset() const { return w.bandwidth(); }
    /// w(i, i+1) for i in [0, N-2]: the paper's neighbouring-frame similarity curve.
    std::vector<float> neighbourSimilarity() const;

    /// Computes w for `features` (N x d, one row per working frame). Cost O(N * maxOffset * d)
    /// time and O(N * maxOffset) memory. Throws std::invalid_argument if maxOffset < 0, the
    /// params are invalid (bandwidth <= 0, scale <= 0, localNeighbour < 1) or a feature is not
    /// finite; throws OperationCancelled when `progress` returns false.
    static FrameSimilarity compute(const Eigen::MatrixXd& features, int maxOffset,
                                   const FrameSimilarityParams& params = {},
                                   const ProgressCallback& progress = {});
};

} // namespace motioncuts
