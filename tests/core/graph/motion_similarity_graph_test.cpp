// SPDX-License-Identifier: MIT
#include "core/graph/motion_similarity_graph.h"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

namespace motioncuts {
namespace {

Eigen::MatrixXd randomWalk(int n, int d, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    Eigen::MatrixXd x = Eigen::MatrixXd::Zero(n, d);
    for (int i = 1; i < n; ++i)
        for (int j = 0; j < d; ++j)
            x(i, j) = x(i - 1, j) + 0.2 * g(rng);
    return x;
}

TEST(MotionSimilarityGraph, BandFollowsSigmaAndTolerance)
{
    EXPECT_EQ(MotionSimilarityGraph::bandFor(150.0, 1e-4, 100000), int(std::ceil(150.0 * std::log(1e4))));
    EXPECT_EQ(MotionSimilarityGraph::bandFor(10.0, 0.5, 1000), int(std::ceil(10.0 * std::log(2.0))));
    EXPECT_EQ(MotionSimilarityGraph::bandFor(150.0, 1e-4, 300), 299); // clipped to N - 1
    EXPECT_EQ(MotionSimilarityGraph::bandFor(150.0, 1e-4, 0), 0);
    EXPECT_THROW(MotionSimilarityGraph::bandFor(0.0, 1e-4, 10), std::invalid_argument);
    EXPECT_THROW(MotionSimilarityGraph::bandFor(5.0, 1.0, 10), std::invalid_argument);
    EXPECT_THROW(MotionSimilarityGraph::bandFor(5.0, 0.0, 10), std::invalid_argument);
}

TEST(MotionSimilarityGraph, WeightsAreFrameSimilarityTimesTemporalProximity)
{
    const FrameSimilarity s = FrameSimilarity::compute(randomWalk(400, 5, 1), 120);
    const double sigma = 12.0;
    const BandedMatrix W = MotionSimilarityGraph::build(s, sigma, 1e-3);
    EXPECT_EQ(W.bandwidth(), MotionSimilarityGraph::bandFor(sigma, 1e-3, 400));
    for (int i = 0; i < 400; i += 5)
        for (int j = i; j <= std::min(399, i + W.bandwidth()); ++j)
            EXPECT_NEAR(W(i, j), s.w(i, j) * std::exp(-(j - i) / sigma), 1e-6);
    EXPECT_EQ(W(0, W.bandwidth() + 1), 0.0f);
}

TEST(MotionSimilarityGraph, ThrowsWhenTheCachedSimilarityIsTooNarrow)
{
    const FrameSimilarity s = FrameSimilarity::compute(randomWalk(500, 3, 2), 20);
    EXPECT_THROW(MotionSimilarityGraph::build(s, 30.0), std::invalid_argument);
    EXPECT_NO_THROW(MotionSimilarityGraph::build(s, 2.0));
}

TEST(MotionSimilarityGraph, TruncationErrorStaysWithinTheDocumentedBound)
{
    const int n = 600;
    const FrameSimilarity full = FrameSimilarity::compute(randomWalk(n, 4, 3), n - 1);
    const double sigma = 20.0;
    for (double tolerance : {1e-1, 1e-2, 1e-4}) {
        const BandedMatrix truncated = MotionSimilarityGraph::build(full, sigma, tolerance);
        ASSERT_LT(truncated.bandwidth(), n - 1);
        // Exact degrees of the untruncated graph, in double.
        double worst = 0.0;
        const std::vector<double> d = truncated.rowSums();
        for (int i = 0; i < n; ++i) {
            double exact = 0.0;
            for (int j = 0; j < n; ++j)
                exact += double(full.w(i, j)) * std::exp(-std::abs(i - j) / sigma);
            worst = std::max(worst, exact - d[std::size_t(i)]);
        }
        EXPECT_GT(worst, 0.0); // something was dropped...
        EXPECT_LE(worst, 2.0 * tolerance * sigma * (1.0 + 1e-5)); // ...but no more than the bound
    }
}

} // namespace
} // namespace motioncuts
