// SPDX-License-Identifier: MIT
#pragma once

#include "core/progress.h"
#include "core/segment/segmentation.h"

#include <Eigen/Core>

#include <vector>

namespace motioncuts {

/// Settings of the offline GMM segmenter (Barbic et al. 2004).
struct GmmSegmenterParams {
    int components = 0;       ///< mixture size; 0 = the k given to segment() (Barbic: the number of behaviours)
    double energy = 0.9;      ///< tau: fraction of the clip's variance the PCA reduction keeps, in (0, 1]
    int maxIterations = 100;  ///< EM iterations before giving up with NotConverged
    double tolerance = 1e-6;  ///< converged when the objective changes by less than tolerance * |objective|
    unsigned seed = 1;        ///< k-means++ initialisation; the same seed gives the same result
    double minSegmentSeconds = 0.0; ///< runs of one component shorter than this are merged into a neighbour (0 = off, as Barbic)
};

/// What the GMM segmenter computed, for plots and tests.
struct GmmSegmenterDetails {
    Segmentation segmentation;
    std::vector<int> frameLabels;      ///< most likely component per frame (before run merging)
    std::vector<double> logLikelihood; ///< data log-likelihood after each E-step
    std::vector<double> objective;     ///< log-likelihood plus the log prior of the ridge; EM never lowers it
    int reducedDimension = 0;          ///< r of the PCA reduction
    int iterations = 0;                ///< E-steps run
};

/// Offline GMM segmentation (Barbic et al., GI 2004): all frames are reduced by PCA to the
/// r dimensions keeping `energy` of the variance, a mixture of K full-covariance Gaussians
/// is fitted by EM (k-means++ start from `seed`, log-sum-exp responsibilities), every
/// frame takes its most likely component, and a cut falls wherever consecutive frames
/// differ. Covariances carry a small ridge for stability: the M-step is the MAP estimate
/// Sigma_k = (S_k + psi I) / (N_k + 1) with psi = 1e-3 x the mean variance per reduced
/// dimension, and weights (N_k + 1) / (N + K); `objective` is what that EM maximises.
class GmmSegmenter {
public:
    /// `X` is N x D, one row per frame at `fps` (used only for minSegmentSeconds); `k` is the
    /// number of behaviours. Segment labels are component indices. ncutValue is NaN.
    /// Identical frames give status Degenerate; EM that does not converge within
    /// maxIterations gives NotConverged with its last labels. Throws std::invalid_argument
    /// for empty or non-finite input, fps <= 0, k < 1, K > N, or parameters out of range.
    /// A false from `progress` gives Cancelled.
    static Segmentation segment(const Eigen::MatrixXd& X, double fps, int k, const GmmSegmenterParams& params = {},
                                const ProgressCallback& progress = {});

    /// As segment(), with the EM history and per-frame labels.
    static GmmSegmenterDetails segmentDetailed(const Eigen::MatrixXd& X, double fps, int k,
                                               const GmmSegmenterParams& params = {},
                                               const ProgressCallback& progress = {});
};

} // namespace motioncuts
