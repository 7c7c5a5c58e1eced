// SPDX-License-Identifier: MIT
#include "core/eval/cut_evaluation.h"

#include "core/eval/optimal_assignment.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace motioncuts {

namespace {

double percent(int numerator, int denominator, bool bothEmpty)
{
    if (denominator == 0)
        return bothEmpty ? 100.0 : 0.0;
    return 100.0 * double(numerator) / double(denominator);
}

} // namespace

CutEvaluation evaluateCuts(const std::vector<int>& reportedCuts, const GroundTruth& truth, const EvaluationOptions& options)
{
    if (!(options.toleranceSeconds >= 0.0) || !std::isfinite(options.toleranceSeconds))
        throw std::invalid_argument("evaluateCuts: toleranceSeconds must be finite and >= 0");
    if (!(options.fps > 0.0) || !std::isfinite(options.fps))
        throw std::invalid_argument("evaluateCuts: fps must be finite and > 0");

    CutEvaluation result;
    const int r = int(reportedCuts.size());
    const int t = int(truth.cuts.size());
    result.reported = r;
    result.truth = t;
    result.reportedMatched.assign(std::size_t(r), false);
    result.matchedTruth.assign(std::size_t(r), -1);

    const double toleranceFrames = options.toleranceSeconds * options.fps;
    auto matchable = [&](int reported, const GroundTruthCut& cut) {
        if (std::abs(double(reported) - double(cut.frame)) <= toleranceFrames)
            return true;
        return options.useTransitionWindows && reported >= cut.windowFirst && reported <= cut.windowLast;
    };
    double maxDistance = 0.0;
    for (int i = 0; i < r; ++i)
        for (int j = 0; j < t; ++j)
            if (matchable(reportedCuts[std::size_t(i)], truth.cuts[std::size_t(j)]))
                maxDistance = std::max(maxDistance, std::abs(double(reportedCuts[std::size_t(i)] - truth.cuts[std::size_t(j)].frame)));
    // One more matched pair must outweigh any saving in distance (see the header).
    const double big = double(std::min(r, t) + 1) * (maxDistance + 1.0);
    Eigen::MatrixXd weights = Eigen::MatrixXd::Zero(r, t);
    for (int i = 0; i < r; ++i)
        for (int j = 0; j < t; ++j)
            if (matchable(reportedCuts[std::size_t(i)], truth.cuts[std::size_t(j)]))
                weights(i, j) = big - std::abs(double(reportedCuts[std::size_t(i)] - truth.cuts[std::size_t(j)].frame));

    const std::vector<int> assignment = maximumWeightAssignment(weights);
    double errorSum = 0.0;
    for (int i = 0; i < r; ++i) {
        const int j = assignment[std::size_t(i)];
        if (j < 0)
            continue;
        result.reportedMatched[std::size_t(i)] = true;
        result.matchedTruth[std::size_t(i)] = j;
        ++result.correct;
        errorSum += std::abs(double(reportedCuts[std::size_t(i)] - truth.cuts[std::size_t(j)].frame)) / options.fps;
    }
    const bool bothEmpty = r == 0 && t == 0;
    result.precision = percent(result.correct, r, bothEmpty);
    result.recall = percent(result.correct, t, bothEmpty);
    result.f1 = result.precision + result.recall > 0.0
        ? 2.0 * result.precision * result.recall / (result.precision + result.recall) : 0.0;
    result.meanBoundaryErrorSeconds = result.correct > 0 ? errorSum / result.correct
                                                         : std::numeric_limits<double>::quiet_NaN();
    return result;
}

} // namespace motioncuts
