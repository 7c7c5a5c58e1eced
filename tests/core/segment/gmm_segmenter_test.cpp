// SPDX-License-Identifier: MIT
#include "core/segment/gmm_segmenter.h"

#include "tests/support/planted_sequence.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

using namespace motioncuts;

namespace {

constexpr double kFps = 30.0;

/// The shared planted sequence (tests/support/planted_sequence.h) with clusters 4 apart,
/// far enough for a mixture model to tell them apart.
Eigen::MatrixXd plantedSequence(const std::vector<int>& lengths, const std::vector<int>& patterns, double noise,
                                unsigned seed = 7)
{
    return test::plantedSequence(lengths, patterns, noise, seed, /*shift=*/4.0, kFps);
}

} // namespace

TEST(GmmSegmenter, FindsPlantedChangesNearTheirFrames)
{
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.02);
    const Segmentation s = GmmSegmenter::segment(x, kFps, 3);
    EXPECT_EQ(s.status, SegmentationStatus::Ok);
    ASSERT_EQ(s.cuts.size(), 2u);
    EXPECT_NEAR(s.cuts[0], 300, 2);
    EXPECT_NEAR(s.cuts[1], 540, 2);
    ASSERT_EQ(s.labels.size(), 3u);
    EXPECT_NE(s.labels[0], s.labels[1]);
    EXPECT_NE(s.labels[1], s.labels[2]);
    EXPECT_NE(s.labels[0], s.labels[2]);
    EXPECT_TRUE(std::isnan(s.ncutValue));
}

TEST(GmmSegmenter, ReturningBehaviourKeepsItsComponent)
{
    const Eigen::MatrixXd x = plantedSequence({300, 300, 300}, {0, 1, 0}, 0.02);
    const Segmentation s = GmmSegmenter::segment(x, kFps, 2);
    ASSERT_EQ(s.cuts.size(), 2u);
    EXPECT_NEAR(s.cuts[0], 300, 2);
    EXPECT_NEAR(s.cuts[1], 600, 2);
    ASSERT_EQ(s.labels.size(), 3u);
    EXPECT_EQ(s.labels[0], s.labels[2]);
    EXPECT_NE(s.labels[0], s.labels[1]);
}

TEST(GmmSegmenter, ObjectiveNeverDecreasesOverEm)
{
    // Heavy noise and more components than behaviours, so EM has work to do.
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.4, 11);
    GmmSegmenterParams params;
    params.components = 5;
    params.tolerance = 0.0; // run all iterations
    params.maxIterations = 60;
    const GmmSegmenterDetails d = GmmSegmenter::segmentDetailed(x, kFps, 3, params);
    ASSERT_EQ(d.objective.size(), 60u);
    ASSERT_EQ(d.logLikelihood.size(), 60u);
    EXPECT_EQ(d.segmentation.status, SegmentationStatus::NotConverged);
    for (size_t i = 1; i < d.objective.size(); ++i) {
        const double slack = 1e-9 * std::abs(d.objective[i]);
        EXPECT_GE(d.objective[i], d.objective[i - 1] - slack) << "iteration " << i;
        // The ridge's prior is tiny against the data term: the likelihood rises too.
        EXPECT_GE(d.logLikelihood[i], d.logLikelihood[i - 1] - 1e-6 * std::abs(d.logLikelihood[i]))
            << "iteration " << i;
    }
    EXPECT_GT(d.objective.back(), d.objective.front());
    EXPECT_GE(d.reducedDimension, 1);
    EXPECT_LE(d.reducedDimension, 6);
}

TEST(GmmSegmenter, SameSeedSameResult)
{
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.4, 11);
    GmmSegmenterParams params;
    params.components = 5;
    params.seed = 42;
    const GmmSegmenterDetails a = GmmSegmenter::segmentDetailed(x, kFps, 3, params);
    const GmmSegmenterDetails b = GmmSegmenter::segmentDetailed(x, kFps, 3, params);
    EXPECT_EQ(a.frameLabels, b.frameLabels);
    EXPECT_EQ(a.objective, b.objective);
    EXPECT_EQ(a.segmentation.cuts, b.segmentation.cuts);
    EXPECT_EQ(a.segmentation.labels, b.segmentation.labels);
}

TEST(GmmSegmenter, ShortRunsAreMergedOnlyWhenAsked)
{
    // A 6-frame burst of pattern 1 inside pattern 0.
    Eigen::MatrixXd x = plantedSequence({300, 300}, {0, 1}, 0.02);
    const Eigen::MatrixXd burst = plantedSequence({6}, {1}, 0.02, 9);
    x.middleRows(150, 6) = burst;
    const Segmentation plain = GmmSegmenter::segment(x, kFps, 2);
    ASSERT_EQ(plain.cuts.size(), 3u);
    EXPECT_EQ(plain.cuts[0], 150);
    EXPECT_EQ(plain.cuts[1], 156);
    GmmSegmenterParams params;
    params.minSegmentSeconds = 1.0;
    const Segmentation merged = GmmSegmenter::segment(x, kFps, 2, params);
    ASSERT_EQ(merged.cuts.size(), 1u);
    EXPECT_EQ(merged.cuts[0], plain.cuts[2]);
    EXPECT_EQ(merged.labels[0], plain.labels[0]);
}

TEST(GmmSegmenter, OneComponentNoCuts)
{
    const Eigen::MatrixXd x = plantedSequence({300, 300}, {0, 1}, 0.02);
    const Segmentation s = GmmSegmenter::segment(x, kFps, 1);
    EXPECT_TRUE(s.cuts.empty());
    EXPECT_EQ(s.labels, (std::vector<int>{0}));
}

TEST(GmmSegmenter, OneDimensionalInput)
{
    Eigen::MatrixXd x(400, 1);
    std::mt19937 generator(5);
    std::normal_distribution<double> gaussian(0.0, 0.5);
    for (int i = 0; i < 400; ++i)
        x(i, 0) = gaussian(generator) + (i < 200 ? 0.0 : 20.0);
    const GmmSegmenterDetails d = GmmSegmenter::segmentDetailed(x, kFps, 2);
    EXPECT_EQ(d.reducedDimension, 1);
    EXPECT_EQ(d.segmentation.cuts, (std::vector<int>{200}));
}

TEST(GmmSegmenter, EdgeCases)
{
    const Eigen::MatrixXd x = plantedSequence({100}, {0}, 0.02);
    EXPECT_THROW(GmmSegmenter::segment(x, kFps, 101), std::invalid_argument);
    EXPECT_THROW(GmmSegmenter::segment(x, kFps, 0), std::invalid_argument);
    EXPECT_THROW(GmmSegmenter::segment(x, 0.0, 2), std::invalid_argument);
    GmmSegmenterParams tooMany;
    tooMany.components = 200;
    EXPECT_THROW(GmmSegmenter::segment(x, kFps, 2, tooMany), std::invalid_argument);
    Eigen::MatrixXd broken = x;
    broken(3, 1) = std::nan("");
    EXPECT_THROW(GmmSegmenter::segment(broken, kFps, 2), std::invalid_argument);

    const Segmentation constant = GmmSegmenter::segment(Eigen::MatrixXd::Constant(50, 3, 1.0), kFps, 3);
    EXPECT_EQ(constant.status, SegmentationStatus::Degenerate);
    EXPECT_TRUE(constant.cuts.empty());

    // As many components as frames still runs (each frame its own cluster is allowed).
    const Segmentation tiny = GmmSegmenter::segment(x.topRows(4), kFps, 4);
    EXPECT_EQ(tiny.labels.size(), tiny.cuts.size() + 1);
}

TEST(GmmSegmenter, IterationLimitGivesNotConverged)
{
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.4, 11);
    GmmSegmenterParams params;
    params.maxIterations = 1;
    const GmmSegmenterDetails d = GmmSegmenter::segmentDetailed(x, kFps, 3, params);
    EXPECT_EQ(d.segmentation.status, SegmentationStatus::NotConverged);
    EXPECT_EQ(d.iterations, 1);
    EXPECT_FALSE(d.segmentation.warnings.empty());
}

TEST(GmmSegmenter, CancelsThroughProgress)
{
    const Eigen::MatrixXd x = plantedSequence({300, 240, 360}, {0, 1, 2}, 0.4, 11);
    GmmSegmenterParams params;
    params.tolerance = 0.0;
    int calls = 0;
    // Cancelled at the second iteration's report: EM can reach an exact fixed point (objective
    // unchanged, "converged" even at tolerance 0) by the third, as it does with -march=native.
    const Segmentation s = GmmSegmenter::segment(x, kFps, 3, params, [&](double) { return ++calls < 2; });
    EXPECT_EQ(s.status, SegmentationStatus::Cancelled);
    EXPECT_TRUE(s.cuts.empty());
    EXPECT_EQ(calls, 2);
}
