// SPDX-License-Identifier: MIT
#include "core/segment/ppca_segmenter.h"

#include "tests/support/planted_sequence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>
#include <stdexcept>

using namespace motioncuts;

namespace {

constexpr double kFps = 30.0;

using test::plantedSequence;

} // namespace

TEST(PpcaSegmenter, FindsPlantedChangesNearTheirFrames)
{
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.02);
    const Segmentation s = PpcaSegmenter::segment(x, kFps);
    EXPECT_EQ(s.status, SegmentationStatus::Ok);
    ASSERT_EQ(s.cuts.size(), 2u);
    // H is sampled every Delta = 3 frames, so the peak is within a step of the change.
    EXPECT_NEAR(s.cuts[0], 300, 4);
    EXPECT_NEAR(s.cuts[1], 540, 4);
    EXPECT_EQ(s.labels, (std::vector<int>{0, 1, 2}));
    EXPECT_TRUE(std::isnan(s.ncutValue));
}

TEST(PpcaSegmenter, HStaysBelowThresholdInsideOneBehaviour)
{
    const Eigen::MatrixXd x = plantedSequence({900}, {2}, 0.02);
    const PpcaSegmenterDetails d = PpcaSegmenter::segmentDetailed(x, kFps);
    EXPECT_TRUE(d.segmentation.cuts.empty());
    ASSERT_FALSE(d.distances.empty());
    for (double h : d.distances)
        EXPECT_LT(h, 15.0);
    // Samples every Delta = 3 frames from T = 38 while a full look-ahead window fits.
    EXPECT_EQ(d.modelEnds.front(), 38);
    EXPECT_EQ(d.modelEnds[1], 41);
    EXPECT_LE(d.modelEnds.back() + 38, 900);
    EXPECT_GT(d.modelEnds.back() + 38 + 3, 900);
}

TEST(PpcaSegmenter, PeakOfHMarksTheCutAndTheModelRestarts)
{
    const Eigen::MatrixXd x = plantedSequence({300, 300, 300}, {0, 1, 0}, 0.02);
    const PpcaSegmenterDetails d = PpcaSegmenter::segmentDetailed(x, kFps);
    const auto& cuts = d.segmentation.cuts;
    ASSERT_EQ(cuts.size(), 2u);
    EXPECT_NEAR(cuts[1], 600, 4);
    EXPECT_EQ(d.modelStarts, (std::vector<int>{0, cuts[0], cuts[1]}));
    ASSERT_EQ(d.modelEnds.size(), d.distances.size());
    // The sample at the cut is above R and higher than both neighbours.
    for (int cut : cuts) {
        size_t at = 0;
        while (at < d.modelEnds.size() && d.modelEnds[at] != cut)
            ++at;
        ASSERT_LT(at + 1, d.modelEnds.size());
        EXPECT_GT(d.distances[at], 15.0);
        EXPECT_GT(d.distances[at], d.distances[at + 1]);
        EXPECT_GE(d.distances[at], d.distances[at - 1]);
    }
    // After each restart the first sample models frames [cut, cut + T); otherwise the
    // window grows by Delta = 3 frames.
    size_t restarts = 0;
    for (size_t i = 1; i < d.modelEnds.size(); ++i) {
        if (d.modelEnds[i] - d.modelEnds[i - 1] == 3)
            continue;
        ASSERT_LT(restarts, cuts.size());
        EXPECT_EQ(d.modelEnds[i], cuts[restarts] + 38);
        ++restarts;
    }
    EXPECT_EQ(restarts, 2u);
}

TEST(PpcaSegmenter, IsDeterministic)
{
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.2, 3);
    EXPECT_EQ(PpcaSegmenter::segment(x, kFps).cuts, PpcaSegmenter::segment(x, kFps).cuts);
}

TEST(PpcaSegmenter, OneDimensionalShiftIsFound)
{
    Eigen::MatrixXd x(600, 1);
    std::mt19937 generator(5);
    std::normal_distribution<double> gaussian(0.0, 1.0);
    for (int i = 0; i < 600; ++i)
        x(i, 0) = gaussian(generator) + (i < 300 ? 0.0 : 10.0);
    const Segmentation s = PpcaSegmenter::segment(x, kFps);
    ASSERT_EQ(s.cuts.size(), 1u);
    EXPECT_NEAR(s.cuts[0], 300, 4);
}

TEST(PpcaSegmenter, TooFewFramesWarnsWithoutCuts)
{
    const Eigen::MatrixXd x = plantedSequence({70}, {0}, 0.02); // < 2T = 76
    const Segmentation s = PpcaSegmenter::segment(x, kFps);
    EXPECT_EQ(s.status, SegmentationStatus::Ok);
    EXPECT_TRUE(s.cuts.empty());
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("too few"), std::string::npos);
}

TEST(PpcaSegmenter, ConstantFeaturesAreDegenerate)
{
    const Segmentation s = PpcaSegmenter::segment(Eigen::MatrixXd::Constant(400, 4, -2.0), kFps);
    EXPECT_EQ(s.status, SegmentationStatus::Degenerate);
    EXPECT_TRUE(s.cuts.empty());
}

TEST(PpcaSegmenter, RejectsBadArguments)
{
    Eigen::MatrixXd x = plantedSequence({300}, {0}, 0.02);
    EXPECT_THROW(PpcaSegmenter::segment(x, -1.0), std::invalid_argument);
    PpcaSegmenterParams bad;
    bad.stepSeconds = 0.0;
    EXPECT_THROW(PpcaSegmenter::segment(x, kFps, bad), std::invalid_argument);
    x(0, 0) = std::numeric_limits<double>::infinity();
    EXPECT_THROW(PpcaSegmenter::segment(x, kFps), std::invalid_argument);
    x(0, 0) = std::nan("");
    EXPECT_THROW(PpcaSegmenter::segment(x, kFps), std::invalid_argument);
}

TEST(PpcaSegmenter, CancelsThroughProgress)
{
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.02);
    int calls = 0;
    const Segmentation s = PpcaSegmenter::segment(x, kFps, {}, [&](double) { return ++calls < 5; });
    EXPECT_EQ(s.status, SegmentationStatus::Cancelled);
    EXPECT_TRUE(s.cuts.empty());
    EXPECT_EQ(calls, 5);
}
