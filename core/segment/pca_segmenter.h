// SPDX-License-Identifier: MIT
#pragma once

#include "core/progress.h"
#include "core/segment/segmentation.h"

#include <Eigen/Core>

#include <vector>

namespace motioncuts {

/// Settings of the online PCA segmenter (Barbic et al. 2004). Times are in seconds and
/// converted with the working rate; the defaults are Barbic's values at 120 fps (k = 240
/// frames, l = 60 frames), i.e. 60 and 15 frames at the paper's 30 fps.
struct PcaSegmenterParams {
    double windowSeconds = 2.0;        ///< k: length of the window the PCA model is fitted to
    double energy = 0.9;               ///< tau: fraction of the window's energy r dims keep, in (0, 1]
    double derivativeLagSeconds = 0.5; ///< l: lag of the error derivative d_i = e_i - e_{i-l}
    double thresholdSigmas = 3.0;      ///< k_sigma: a cut fires when d_i > mean + k_sigma * std
};

/// What the online PCA segmenter saw, for plots and tests.
struct PcaSegmenterDetails {
    Segmentation segmentation;
    std::vector<double> derivative; ///< d_i per input frame (size N); NaN where not evaluated
    std::vector<int> modelStarts;   ///< first frame of every model window: 0, then each cut
    std::vector<int> dimensions;    ///< r of every model window (same size as modelStarts)
};

/// Online PCA segmentation (Barbic et al., "Segmenting Motion Capture Data into Distinct
/// Behaviors", GI 2004). From the start s, the first k frames give a centre and the r
/// principal directions keeping `energy`. e_i is the total squared error of projecting
/// frames s..i onto that subspace; it is a running sum of per-frame errors, so the scan
/// is O(N * D * r) plus one k x D SVD per model. d_i = e_i - e_{i-l} is evaluated for
/// i >= s + k - 1 + l; a cut is placed at frame i when d_i > mean + k_sigma * std of the
/// earlier d values since s, and the whole procedure restarts from i.
///
/// Warm-up: a cut may fire only once at least k earlier d values exist since the restart.
/// Neighbouring d values share l - 1 of their l frames, so half a second of them is about
/// one independent sample; with only l values the std is underestimated and noise alone
/// cut every few seconds. Hence a change inside the first 2k + l frames after a start is
/// not detected. Even so, on white noise the 3-sigma rule fires about once per 30 s of
/// steady motion (measured on the synthetic data of the tests).
class PcaSegmenter {
public:
    /// `X` is N x D, one row per frame at `fps` (working frames per second). Cuts are 0-based
    /// row indices; ncutValue is NaN. N < 2k + l gives no cuts and a warning; identical
    /// frames give status Degenerate. Throws std::invalid_argument for empty or non-finite
    /// input, fps <= 0, or parameters out of range. A false from `progress` gives Cancelled.
    static Segmentation segment(const Eigen::MatrixXd& X, double fps, const PcaSegmenterParams& params = {},
                                const ProgressCallback& progress = {});

    /// As segment(), with the derivative curve and model windows.
    static PcaSegmenterDetails segmentDetailed(const Eigen::MatrixXd& X, double fps,
                                               const PcaSegmenterParams& params = {},
                                               const ProgressCallback& progress = {});
};

} // namespace motioncuts
