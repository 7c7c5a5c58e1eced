// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"
#include "core/progress.h"

#include <string>
#include <vector>

namespace motioncuts {

class SegmentationEngine;

/// Automatic sigma and K, and the evidence behind them.
struct ParameterSuggestion {
    double sigmaFrames = 0.0;          ///< working frames
    int k = 1;
    std::vector<double> ncutPerK;      ///< optimal contiguous Ncut for K = 1..maxK (index K-1)
    std::vector<double> separationPerK; ///< least separation between adjacent segments for each K (pooled SDs)
    std::vector<double> unexplainedPerK; ///< within-segment feature variance / total variance, for each K
    std::string rationale;             ///< one line for logs and the UI
};

/// How K is chosen from the optimal contiguous segmentations for K = 1..maxK.
enum class KRule {
    /// The largest K whose neighbouring segments are all >= threshold pooled within-segment
    /// standard deviations apart (means of the features).
    Separation,
    /// The K minimising U(K) + threshold * (K - 1), U(K) the fraction of feature variance left
    /// within segments (a piecewise-constant fit): a fixed price per extra segment.
    Penalised,
};

/// The knobs of suggestParameters(); the defaults were chosen on splices of single-behaviour
/// clips (motioncuts-cli evaluate-splices on tests/benchmarks/splices, Bandai and CMU 02).
struct SuggestionOptions {
    KRule kRule = KRule::Penalised;
    /// Separation: pooled SDs; Penalised: price per extra segment (dimensionless). 0.05 had the
    /// best mean F1 on the splices (0.03-0.12 tried); Separation at any threshold was worse.
    double kThreshold = 0.05;
    /// Candidate sigmas, seconds. One candidate: sigma is fixed to it. Several: the one whose
    /// segmentation is most stable when sigma moves to a neighbouring candidate (on the
    /// splices these did as well as the best fixed sigma; 2-12 s did worse).
    std::vector<double> sigmaSeconds = {5.0, 10.0, 20.0};
    int maxK = 20;            ///< largest K searched
};

/// Proposes sigma and K for `params` (its method, features and rate are kept).
///
/// K (when params.autoK): options.kRule on the optimal contiguous segmentations of every
/// K <= maxK (one ExactNcut::solve). Ncut alone cannot pick K: its optimum grows smoothly
/// with K. sigma (when params.autoSigma): see SuggestionOptions::sigmaSeconds.
ParameterSuggestion suggestParameters(SegmentationEngine& engine, const SegmentationParams& params,
                                      const ProgressCallback& progress = {}, const SuggestionOptions& options = {});

} // namespace motioncuts
