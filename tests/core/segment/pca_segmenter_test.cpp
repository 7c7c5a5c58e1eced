// SPDX-License-Identifier: MIT
#include "core/segment/pca_segmenter.h"

#include "tests/support/planted_sequence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace motioncuts;

namespace {

constexpr double kFps = 30.0;

using test::plantedSequence;

/// True when some cut lies in [change, change + tolerance]: the online detectors fire once
/// the new behaviour's frames have entered the error sums.
bool cutSoonAfter(const std::vector<int>& cuts, int change, int tolerance)
{
    for (int cut : cuts)
        if (cut >= change && cut <= change + tolerance)
            return true;
    return false;
}

} // namespace

TEST(PcaSegmenter, FindsPlantedChangesNearTheirFrames)
{
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.02);
    const Segmentation s = PcaSegmenter::segment(x, kFps);
    EXPECT_EQ(s.status, SegmentationStatus::Ok);
    EXPECT_TRUE(cutSoonAfter(s.cuts, 300, 5));
    EXPECT_TRUE(cutSoonAfter(s.cuts, 540, 5));
    // A 3-sigma test on noisy d raises about one false alarm per 30 s of steady motion
    // (measured over 40 seeds); allow one here.
    EXPECT_LE(s.cuts.size(), 3u);
    EXPECT_EQ(s.labels.size(), s.cuts.size() + 1);
    for (size_t i = 0; i < s.labels.size(); ++i)
        EXPECT_EQ(s.labels[i], int(i));
    EXPECT_TRUE(std::isnan(s.ncutValue));
}

TEST(PcaSegmenter, NoCutsInsideOneNoiseFreeBehaviour)
{
    // Without noise d is constant (l spans whole periods of the residual harmonic), so only
    // rounding could exceed the threshold: it must not.
    const Eigen::MatrixXd x = plantedSequence({900}, {1}, 0.0);
    const PcaSegmenterDetails d = PcaSegmenter::segmentDetailed(x, kFps);
    EXPECT_TRUE(d.segmentation.cuts.empty());
    EXPECT_EQ(d.segmentation.labels, (std::vector<int>{0}));
    EXPECT_GT(d.derivative[500], 0.0); // a residual is there: the harmonic is outside the plane
}

TEST(PcaSegmenter, RestartsTheModelAtEveryCut)
{
    // A -> B -> A: the return to A is only detected because the model restarted on B.
    const Eigen::MatrixXd x = plantedSequence({300, 300, 300}, {0, 1, 0}, 0.02);
    const PcaSegmenterDetails d = PcaSegmenter::segmentDetailed(x, kFps);
    ASSERT_EQ(d.segmentation.cuts.size(), 2u);
    EXPECT_TRUE(cutSoonAfter(d.segmentation.cuts, 300, 5));
    EXPECT_TRUE(cutSoonAfter(d.segmentation.cuts, 600, 5));
    ASSERT_EQ(d.modelStarts.size(), 3u);
    EXPECT_EQ(d.modelStarts[0], 0);
    EXPECT_EQ(d.modelStarts[1], d.segmentation.cuts[0]);
    EXPECT_EQ(d.modelStarts[2], d.segmentation.cuts[1]);
    EXPECT_EQ(d.dimensions, (std::vector<int>{2, 2, 2})); // a circle: 2 dims keep 90 %
    // The derivative is only evaluated from s + k - 1 + l (k = 60, l = 15 at 30 fps).
    EXPECT_TRUE(std::isnan(d.derivative[73]));
    EXPECT_FALSE(std::isnan(d.derivative[74]));
    const int restart = d.segmentation.cuts[0];
    EXPECT_FALSE(std::isnan(d.derivative[size_t(restart + 74)]));
}

TEST(PcaSegmenter, ConstantsScaleWithTheFrameRate)
{
    // The same motion sampled at 120 fps: cuts land on the same times.
    const Eigen::MatrixXd slow = plantedSequence({300, 300}, {0, 2}, 0.02);
    Eigen::MatrixXd fast(4 * slow.rows(), slow.cols());
    for (Eigen::Index i = 0; i < fast.rows(); ++i)
        fast.row(i) = slow.row(i / 4);
    const Segmentation a = PcaSegmenter::segment(slow, kFps);
    const Segmentation b = PcaSegmenter::segment(fast, 4 * kFps);
    ASSERT_FALSE(a.cuts.empty());
    ASSERT_FALSE(b.cuts.empty());
    EXPECT_NEAR(a.cuts[0] / 30.0, 10.0, 0.2);
    EXPECT_NEAR(b.cuts[0] / 120.0, 10.0, 0.2);
}

TEST(PcaSegmenter, IsDeterministic)
{
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.2, 3);
    const Segmentation a = PcaSegmenter::segment(x, kFps);
    const Segmentation b = PcaSegmenter::segment(x, kFps);
    EXPECT_EQ(a.cuts, b.cuts);
}

TEST(PcaSegmenter, TooFewFramesWarnsWithoutCuts)
{
    const Eigen::MatrixXd x = plantedSequence({50}, {0}, 0.02);
    const Segmentation s = PcaSegmenter::segment(x, kFps);
    EXPECT_EQ(s.status, SegmentationStatus::Ok);
    EXPECT_TRUE(s.cuts.empty());
    EXPECT_EQ(s.labels, (std::vector<int>{0}));
    ASSERT_EQ(s.warnings.size(), 1u);
    EXPECT_NE(s.warnings[0].find("too few"), std::string::npos);
}

TEST(PcaSegmenter, ConstantFeaturesAreDegenerate)
{
    const Eigen::MatrixXd x = Eigen::MatrixXd::Constant(400, 5, 0.25);
    const Segmentation s = PcaSegmenter::segment(x, kFps);
    EXPECT_EQ(s.status, SegmentationStatus::Degenerate);
    EXPECT_TRUE(s.cuts.empty());
}

TEST(PcaSegmenter, HeldPoseThenMotionCuts)
{
    // A window without spread (r = 0): every later error is the distance from the pose.
    Eigen::MatrixXd x = plantedSequence({300, 300}, {0, 1}, 0.02);
    x.topRows(300).setConstant(0.5);
    const Segmentation s = PcaSegmenter::segment(x, kFps);
    ASSERT_EQ(s.cuts.size(), 1u);
    EXPECT_NEAR(s.cuts[0], 300, 2);
}

TEST(PcaSegmenter, OneDimensionalInputNeverCuts)
{
    // With D = 1 the single direction keeps all energy, so every projection error is zero.
    Eigen::MatrixXd x(600, 1);
    for (int i = 0; i < 600; ++i)
        x(i, 0) = i < 300 ? std::sin(i * 0.3) : 5.0 + 3.0 * std::sin(i * 0.1);
    const Segmentation s = PcaSegmenter::segment(x, kFps);
    EXPECT_EQ(s.status, SegmentationStatus::Ok);
    EXPECT_TRUE(s.cuts.empty());
}

TEST(PcaSegmenter, RejectsBadArguments)
{
    Eigen::MatrixXd x = plantedSequence({300}, {0}, 0.02);
    EXPECT_THROW(PcaSegmenter::segment(x, 0.0), std::invalid_argument);
    EXPECT_THROW(PcaSegmenter::segment(Eigen::MatrixXd(0, 3), kFps), std::invalid_argument);
    PcaSegmenterParams bad;
    bad.energy = 1.5;
    EXPECT_THROW(PcaSegmenter::segment(x, kFps, bad), std::invalid_argument);
    x(10, 2) = std::nan("");
    EXPECT_THROW(PcaSegmenter::segment(x, kFps), std::invalid_argument);
}

TEST(PcaSegmenter, CancelsThroughProgress)
{
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.02);
    int calls = 0;
    const Segmentation s = PcaSegmenter::segment(x, kFps, {}, [&](double) { return ++calls < 2; });
    EXPECT_EQ(s.status, SegmentationStatus::Cancelled);
    EXPECT_TRUE(s.cuts.empty());
    double last = -1.0;
    PcaSegmenter::segment(x, kFps, {}, [&](double f) {
        EXPECT_GE(f, last);
        last = f;
        return true;
    });
    EXPECT_DOUBLE_EQ(last, 1.0);
}
