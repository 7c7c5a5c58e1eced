// SPDX-License-Identifier: MIT
#pragma once

#include "core/eval/frame_accuracy.h" // evaluation callers usually want both
#include "core/io/ground_truth.h"

#include <vector>

namespace motioncuts {

struct EvaluationOptions {
    double toleranceSeconds = 1.0;  ///< a cut within this of a true cut is correct
    double fps = 120.0;             ///< rate of the frame numbers (reported and ground truth)
    bool useTransitionWindows = true; ///< a cut inside [windowFirst, windowLast] is also correct
};

/// Reported cuts scored against the ground truth (the paper's precision and recall).
struct CutEvaluation {
    int reported = 0; ///< number of reported cuts
    int truth = 0;    ///< number of ground-truth cuts
    int correct = 0;  ///< size of the one-to-one matching
    double precision = 0.0; ///< 100 * correct / reported (100 if both lists are empty, 0 if only reported is empty)
    double recall = 0.0;    ///< 100 * correct / truth (100 if both are empty, 0 if only truth is empty)
    double f1 = 0.0;        ///< harmonic mean of precision and recall, in percent (0 if both are 0)
    double meanBoundaryErrorSeconds = 0.0; ///< mean |reported - truth.frame| / fps over matched pairs; NaN if none
    std::vector<bool> reportedMatched;     ///< per reported cut
    std::vector<int> matchedTruth;         ///< per reported cut: index into truth.cuts, or -1
};

/// Matches `reportedCuts` (source frame numbers at options.fps, first frame of each new
/// segment, any order) one-to-one to truth.cuts. A pair may match when
/// |reported - cut.frame| <= toleranceSeconds * fps, or (useTransitionWindows) when
/// windowFirst <= reported <= windowLast. The matching has maximum cardinality and, among
/// those, minimum total |reported - cut.frame| (Hungarian assignment with weights
/// BIG - distance, BIG > min(R, T) * max distance, so one more pair always outweighs any
/// distance saving; a sorted monotone DP would also do but needs the match intervals to be
/// ordered like the cuts, which odd ground-truth windows need not be).
/// Throws std::invalid_argument if toleranceSeconds < 0 or fps <= 0.
CutEvaluation evaluateCuts(const std::vector<int>& reportedCuts, const GroundTruth& truth,
                           const EvaluationOptions& options = {});

} // namespace motioncuts
