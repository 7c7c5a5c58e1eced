// SPDX-License-Identifier: MIT
#pragma once

#include "core/progress.h"
#include "core/segment/segmentation.h"

#include <Eigen/Core>

#include <vector>

namespace motioncuts {

/// Settings of the online probabilistic-PCA segmenter (Barbic et al. 2004). Times are in
/// seconds and converted with the working rate; the defaults are Barbic's values at 120 fps
/// (T = 150 frames, Delta = 10 frames), i.e. 38 and 3 frames at the paper's 30 fps.
struct PpcaSegmenterParams {
    double windowSeconds = 1.25;   ///< T: initial model window, and the length of the window H looks ahead
    double energy = 0.95;          ///< tau: fraction of the model's variance its r dims keep, in (0, 1]
    double stepSeconds = 1.0 / 12; ///< Delta: how much the modelled window grows per step
    double threshold = 15.0;       ///< R: a peak of H above R is a cut (H is a squared Mahalanobis distance)
};

/// What the PPCA segmenter saw, for plots and tests.
struct PpcaSegmenterDetails {
    Segmentation segmentation;
    std::vector<int> modelEnds;     ///< one per H sample: the modelled frames are [start, end)
    std::vector<double> distances;  ///< H per sample: mean squared Mahalanobis distance of frames [end, end + T)
    std::vector<int> modelStarts;   ///< first frame of every model: 0, then each cut
};

/// Online PPCA segmentation (Barbic et al., GI 2004). From the start s, the frames [s, e)
/// (e = s + T at first) are modelled as a Gaussian N(mean, C), C = W W^T + s2 I, with r
/// keeping `energy` of the variance and s2 the mean of the other D - r eigenvalues of the
/// sample covariance. H(e) is the mean squared Mahalanobis distance of frames [e, e + T),
/// evaluated in the eigenbasis (sum_j p_j^2 / lambda_j + residual^2 / s2), never by
/// inverting C. The window grows by Delta (a running scatter matrix, one D x D symmetric
/// eigendecomposition per step). A cut is placed at e when H(e) > R and the next H is
/// lower (a peak above R); the procedure then restarts with s = e.
///
/// Scale of R: on the training frames the mean squared Mahalanobis distance is exactly D,
/// so R = 15 only separates anything for D well under 15. On CMU quaternion features
/// (D = 116) H never drops below ~200, and every local peak of H becomes a cut (about one
/// per T + a few Delta). R is kept at Barbic's value as specified; raise it for such data.
class PpcaSegmenter {
public:
    /// `X` is N x D, one row per frame at `fps`. Cuts are 0-based row indices; ncutValue is
    /// NaN. N < 2T gives no cuts and a warning; identical frames give status Degenerate.
    /// Throws std::invalid_argument for empty or non-finite input, fps <= 0, or parameters
    /// out of range. A false from `progress` gives Cancelled.
    static Segmentation segment(const Eigen::MatrixXd& X, double fps, const PpcaSegmenterParams& params = {},
                                const ProgressCallback& progress = {});

    /// As segment(), with the H curve and the model starts.
    static PpcaSegmenterDetails segmentDetailed(const Eigen::MatrixXd& X, double fps,
                                                const PpcaSegmenterParams& params = {},
                                                const ProgressCallback& progress = {});
};

} // namespace motioncuts
