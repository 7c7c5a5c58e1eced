// SPDX-License-Identifier: MIT
#include "core/eval/cut_evaluation.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace motioncuts {
namespace {

GroundTruth truthWithCuts(std::vector<GroundTruthCut> cuts)
{
    GroundTruth t;
    t.trial = "test";
    t.fps = 120.0;
    t.frameCount = 10000;
    t.cuts = std::move(cuts);
    return t;
}

TEST(CutEvaluation, PerfectAnswerScoresHundred)
{
    const GroundTruth t = truthWithCuts({{1000, 1000, 1000}, {3000, 2990, 3010}});
    const CutEvaluation e = evaluateCuts({1000, 3000}, t);
    EXPECT_EQ(e.reported, 2);
    EXPECT_EQ(e.truth, 2);
    EXPECT_EQ(e.correct, 2);
    EXPECT_DOUBLE_EQ(e.precision, 100.0);
    EXPECT_DOUBLE_EQ(e.recall, 100.0);
    EXPECT_DOUBLE_EQ(e.f1, 100.0);
    EXPECT_DOUBLE_EQ(e.meanBoundaryErrorSeconds, 0.0);
    EXPECT_EQ(e.matchedTruth, (std::vector<int>{0, 1}));
}

TEST(CutEvaluation, ToleranceIsInSeconds)
{
    const GroundTruth t = truthWithCuts({{1000, 1000, 1000}});
    EXPECT_EQ(evaluateCuts({1120}, t).correct, 1);  // exactly 1 s at 120 fps
    EXPECT_EQ(evaluateCuts({1121}, t).correct, 0);
    EXPECT_EQ(evaluateCuts({880}, t).correct, 1);
    EvaluationOptions halfSecond;
    halfSecond.toleranceSeconds = 0.5;
    EXPECT_EQ(evaluateCuts({1100}, t, halfSecond).correct, 0);
    EXPECT_EQ(evaluateCuts({1060}, t, halfSecond).correct, 1);
    EvaluationOptions thirty;
    thirty.fps = 30.0; // the same numbers read as 30 fps frames: 1 s = 30 frames
    EXPECT_EQ(evaluateCuts({1031}, t, thirty).correct, 0);
    EXPECT_NEAR(evaluateCuts({1030}, t, thirty).meanBoundaryErrorSeconds, 1.0, 1e-12);
}

TEST(CutEvaluation, TransitionWindowCountsBeyondTheTolerance)
{
    const GroundTruth t = truthWithCuts({{2000, 1700, 2400}});
    EXPECT_EQ(evaluateCuts({2350}, t).correct, 1); // 350 frames away but inside the window
    EXPECT_NEAR(evaluateCuts({2350}, t).meanBoundaryErrorSeconds, 350.0 / 120.0, 1e-12);
    EXPECT_EQ(evaluateCuts({2401}, t).correct, 0);
    EvaluationOptions noWindows;
    noWindows.useTransitionWindows = false;
    EXPECT_EQ(evaluateCuts({2350}, t, noWindows).correct, 0);
    EXPECT_EQ(evaluateCuts({2100}, t, noWindows).correct, 1);
}

TEST(CutEvaluation, MatchingIsOneToOne)
{
    const GroundTruth t = truthWithCuts({{1000, 1000, 1000}});
    const CutEvaluation e = evaluateCuts({990, 1030}, t);
    EXPECT_EQ(e.correct, 1);
    EXPECT_DOUBLE_EQ(e.precision, 50.0);
    EXPECT_DOUBLE_EQ(e.recall, 100.0);
    EXPECT_NEAR(e.f1, 2.0 * 50.0 * 100.0 / 150.0, 1e-12);
    EXPECT_EQ(e.reportedMatched, (std::vector<bool>{true, false})); // the nearer one is kept
    EXPECT_NEAR(e.meanBoundaryErrorSeconds, 10.0 / 120.0, 1e-12);
}

TEST(CutEvaluation, MaximumMatchingBeatsGreedyNearest)
{
    // Reported 1050 is nearest to truth 1100, but matching it to 1000 lets 1180 take 1100.
    const GroundTruth t = truthWithCuts({{1000, 1000, 1000}, {1100, 1100, 1100}});
    const CutEvaluation e = evaluateCuts({1050, 1180}, t);
    EXPECT_EQ(e.correct, 2);
    EXPECT_EQ(e.matchedTruth, (std::vector<int>{0, 1}));
    // Among maximum matchings the total distance is minimal: 50 + 80, not 60 + ... (crossing).
    const CutEvaluation f = evaluateCuts({1040, 1060}, t);
    EXPECT_EQ(f.matchedTruth, (std::vector<int>{0, 1}));
    EXPECT_NEAR(f.meanBoundaryErrorSeconds, (40.0 + 40.0) / 2.0 / 120.0, 1e-12);
}

TEST(CutEvaluation, EmptyListsFollowTheDocumentedConventions)
{
    const GroundTruth none = truthWithCuts({});
    const GroundTruth one = truthWithCuts({{500, 500, 500}});
    const CutEvaluation both = evaluateCuts({}, none);
    EXPECT_DOUBLE_EQ(both.precision, 100.0);
    EXPECT_DOUBLE_EQ(both.recall, 100.0);
    EXPECT_TRUE(std::isnan(both.meanBoundaryErrorSeconds));
    const CutEvaluation noReported = evaluateCuts({}, one);
    EXPECT_EQ(noReported.correct, 0);
    EXPECT_DOUBLE_EQ(noReported.precision, 0.0);
    EXPECT_DOUBLE_EQ(noReported.recall, 0.0);
    EXPECT_DOUBLE_EQ(noReported.f1, 0.0);
    const CutEvaluation noTruth = evaluateCuts({500}, none);
    EXPECT_DOUBLE_EQ(noTruth.precision, 0.0);
    EXPECT_DOUBLE_EQ(noTruth.recall, 0.0);
    EXPECT_EQ(noTruth.reportedMatched, std::vector<bool>{false});
}

TEST(CutEvaluation, RejectsBadOptions)
{
    EvaluationOptions o;
    o.fps = 0.0;
    EXPECT_THROW(evaluateCuts({}, truthWithCuts({}), o), std::invalid_argument);
    o = {};
    o.toleranceSeconds = -1.0;
    EXPECT_THROW(evaluateCuts({}, truthWithCuts({}), o), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
