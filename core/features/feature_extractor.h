// SPDX-License-Identifier: MIT
#pragma once

#include "core/features/feature_matrix.h"
#include "core/features/feature_set.h"
#include "core/progress.h"
#include "core/skeleton/clip.h"

#include <vector>

namespace motioncuts {

/// How features are computed. Times are in seconds so that they mean the same at any rate.
struct FeatureOptions {
    double workingFps = 30.0;       ///< the clip is resampled (nearest source frame) to this rate
    double windowSeconds = 1.0;     ///< FeatureSet::Windowed: width of the mean/spread window
    bool standardise = true;        ///< z-score every column (constant columns are dropped)
    double reducedEnergy = 0.0;     ///< > 0: project onto the principal axes keeping this energy fraction
    int maxReducedDimension = 64;   ///< cap on the projected dimension
};

/// Turns a clip into a FeatureMatrix at the working rate.
///
/// Every set is invariant to where the performer stands and which way they face:
/// - RootDistances: the paper's F^k, metres; columns that never vary (CMU's lhipjoint,
///   rhipjoint and lowerback hang rigidly off the root) are dropped.
/// - JointAngles: three blocks, each scaled to unit total variance so none dominates by its
///   dimension: sin/cos of every non-root rotation dof; root attitude in the heading frame
///   and root height; joint and root velocities in the heading frame (metres/second).
/// - Windowed: JointAngles summarised per frame by mean and standard deviation over a
///   centred window, so that a periodic behaviour (a walk cycle) looks constant in time.
/// - Quaternions: Barbic et al.'s local joint rotations (see quaternion_features.h).
class FeatureExtractor {
public:
    /// Throws std::invalid_argument for an empty clip or non-positive rates.
    static FeatureMatrix extract(const Clip& clip, FeatureSet set, const FeatureOptions& options = {},
                                 const ProgressCallback& progress = {});

    /// FeatureSet::Windowed once per options (windows, projections; one working rate), from one
    /// computation of the joint angles they summarise: what `extract` gives for each, at the
    /// cost of one set's kinematics (the engine's segmentation and refinement sets).
    static std::vector<FeatureMatrix> extractWindowed(const Clip& clip, const std::vector<FeatureOptions>& sets,
                                                      const ProgressCallback& progress = {});

    /// Motion rows (0-based) sampled at `workingFps` from a clip of `frameCount` rows at `sourceFps`.
    static std::vector<int> sampleRows(int frameCount, double sourceFps, double workingFps);

    /// In place: z-score each column, dropping columns whose spread is below `epsilon`.
    static void standardiseColumns(FeatureMatrix& features, double epsilon = 1e-9);

    /// In place: projects onto the leading principal axes keeping `energy` of the variance,
    /// at most `maxDimension` of them. Distances between frames are nearly preserved.
    static void reduceDimension(FeatureMatrix& features, double energy, int maxDimension);
};

} // namespace motioncuts
