// SPDX-License-Identifier: MIT
#include "core/graph/frame_similarity.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <stdexcept>
#include <vector>

namespace motioncuts {
namespace {

Eigen::MatrixXd randomFeatures(int n, int d, unsigned seed)
{
    std::mt19937 rng(seed);
    std::normal_distribution<double> g(0.0, 1.0);
    Eigen::MatrixXd x(n, d);
    // A random walk, like motion: neighbouring frames are close.
    for (int j = 0; j < d; ++j)
        x(0, j) = g(rng);
    for (int i = 1; i < n; ++i)
        for (int j = 0; j < d; ++j)
            x(i, j) = x(i - 1, j) + 0.3 * g(rng);
    return x;
}

double distance2(const Eigen::MatrixXd& x, int i, int j) { return (x.row(i) - x.row(j)).squaredNorm(); }

TEST(FrameSimilarity, MatchesDirectGaussianWithGivenBandwidth)
{
    const Eigen::MatrixXd x = randomFeatures(700, 9, 1); // several GEMM blocks
    FrameSimilarityParams params;
    params.bandwidth = 2.5;
    const FrameSimilarity s = FrameSimilarity::compute(x, 300, params);
    ASSERT_EQ(s.frameCount(), 700);
    ASSERT_EQ(s.maxOffset(), 300);
    EXPECT_DOUBLE_EQ(s.bandwidth, 2.5);
    // Error bound. compute() shifts a block of frames by their mean c, rounds the shifted
    // coordinates to float (a' = a(1 + e), |e| <= u = 2^-24 per entry), takes the products a'.b'
    // in float, |a'|^2 and |b'|^2 summed in double then rounded to float, and
    // d2 = (|a'|^2 + |b'|^2) - 2 a'.b' in float. With R >= |a - c|, |b - c| (here the clip's
    // diameter D, since c is a mean of frames of the clip; also |a - b| <= D):
    //  - rounding the points moves d2 by <= 2 |a - b| u (|a| + |b|) <= 4 u D^2;
    //  - a float dot product of d terms is off by <= gamma_d sum |a_k b_k| <= gamma_d |a||b|,
    //    gamma_d = d u / (1 - d u), in any summation order: d2 = ... - 2 a.b moves <= 2 gamma_d D^2;
    //  - rounding the two norms: <= u (|a|^2 + |b|^2) <= 2 u D^2; their float sum: <= 2 u D^2;
    //    the float difference (the result, <= D^2): <= u D^2.
    // So |d2 - d2_exact| <= (2 gamma_d + 9 u) D^2 and, exp being monotone,
    // |w - w_exact| <= max(w, w_exact) (2 gamma_d + 9 u) D^2 / (2 h^2), plus the float exp and
    // rounding of w (a few ulps of w <= 1: within 1e-6).
    double diameter2 = 0.0;
    for (int i = 0; i < 700; ++i)
        for (int j = i + 1; j < 700; ++j)
            diameter2 = std::max(diameter2, distance2(x, i, j));
    const double u = std::ldexp(1.0, -24), d = double(x.cols());
    const double relative = (2.0 * d * u / (1.0 - d * u) + 9.0 * u) * diameter2 / (2.0 * 2.5 * 2.5);
    for (int i = 0; i < 700; i += 7)
        for (int j = i; j < std::min(700, i + 301); j += 3) {
            const double expected = std::exp(-distance2(x, i, j) / (2.0 * 2.5 * 2.5));
            const double bound = 1e-6 + std::max<double>(expected, s.w(i, j)) * relative;
            EXPECT_NEAR(s.w(i, j), expected, bound) << i << "," << j;
            EXPECT_EQ(s.w(i, j), s.w(j, i));
        }
    EXPECT_EQ(s.w(0, 301), 0.0f); // outside the band
}

TEST(FrameSimilarity, MedianHeuristicIsTheMedianPairDistance)
{
    const Eigen::MatrixXd x = randomFeatures(120, 4, 2);
    const int offset = 25;
    const FrameSimilarity s = FrameSimilarity::compute(x, offset);
    std::vector<double> d;
    for (int i = 0; i < 120; ++i)
        for (int o = 1; o <= offset && i + o < 120; ++o)
            d.push_back(std::sqrt(distance2(x, i, i + o)));
    // Fewer pairs than the sample cap: every pair is used; the upper median is taken.
    std::nth_element(d.begin(), d.begin() + std::ptrdiff_t(d.size() / 2), d.end());
    EXPECT_NEAR(s.bandwidth, d[d.size() / 2], 1e-5 * d[d.size() / 2]);

    FrameSimilarityParams doubled;
    doubled.bandwidthScale = 2.0;
    EXPECT_NEAR(FrameSimilarity::compute(x, offset, doubled).bandwidth, 2.0 * s.bandwidth, 1e-9);
}

TEST(FrameSimilarity, NeighbourSimilarityIsTheFirstOffDiagonal)
{
    const Eigen::MatrixXd x = randomFeatures(50, 3, 3);
    const FrameSimilarity s = FrameSimilarity::compute(x, 5);
    const std::vector<float> n = s.neighbourSimilarity();
    ASSERT_EQ(n.size(), 49u);
    for (int i = 0; i < 49; ++i) {
        EXPECT_EQ(n[std::size_t(i)], s.w(i, i + 1));
        EXPECT_GT(n[std::size_t(i)], 0.0f);
        EXPECT_LE(n[std::size_t(i)], 1.0f);
    }
    EXPECT_EQ(s.w(10, 10), 1.0f);
}

TEST(FrameSimilarity, LocalKernelUsesTheKthNearestNeighbourScale)
{
    const Eigen::MatrixXd x = randomFeatures(80, 3, 4);
    FrameSimilarityParams params;
    params.kernel = FrameSimilarityParams::Kernel::Local;
    params.localNeighbour = 3;
    const int offset = 10;
    const FrameSimilarity s = FrameSimilarity::compute(x, offset, params);
    ASSERT_EQ(s.localScales.size(), 80u);
    for (int i = 0; i < 80; ++i) {
        std::vector<double> d;
        for (int j = std::max(0, i - offset); j <= std::min(79, i + offset); ++j)
            if (j != i)
                d.push_back(std::sqrt(distance2(x, i, j)));
        std::sort(d.begin(), d.end());
        EXPECT_NEAR(s.localScales[std::size_t(i)], d[2], 1e-5 * d[2]) << i;
    }
    const int i = 40, j = 45;
    const double expected = std::exp(-distance2(x, i, j) / (2.0 * s.localScales[40] * s.localScales[45]));
    EXPECT_NEAR(s.w(i, j), expected, 1e-6);
}

TEST(FrameSimilarity, IdenticalFramesGiveUnitSimilarity)
{
    const Eigen::MatrixXd x = Eigen::MatrixXd::Constant(30, 4, 0.7);
    const FrameSimilarity s = FrameSimilarity::compute(x, 8);
    EXPECT_TRUE(std::isfinite(s.bandwidth));
    for (int i = 0; i < 30; ++i)
        for (int j = i; j < std::min(30, i + 9); ++j)
            EXPECT_EQ(s.w(i, j), 1.0f);
}

TEST(FrameSimilarity, OffsetIsClippedToTheClip)
{
    const FrameSimilarity s = FrameSimilarity::compute(randomFeatures(10, 2, 5), 100);
    EXPECT_EQ(s.maxOffset(), 9);
    EXPECT_GT(s.w(0, 9), 0.0f);
}

TEST(FrameSimilarity, RejectsBadArguments)
{
    const Eigen::MatrixXd x = randomFeatures(10, 2, 6);
    EXPECT_THROW(FrameSimilarity::compute(x, -1), std::invalid_argument);
    FrameSimilarityParams p;
    p.bandwidth = 0.0;
    EXPECT_THROW(FrameSimilarity::compute(x, 3, p), std::invalid_argument);
    p = {};
    p.bandwidthScale = -1.0;
    EXPECT_THROW(FrameSimilarity::compute(x, 3, p), std::invalid_argument);
    Eigen::MatrixXd bad = x;
    bad(3, 1) = std::nan("");
    EXPECT_THROW(FrameSimilarity::compute(bad, 3), std::invalid_argument);
}

TEST(FrameSimilarity, CancelsThroughTheProgressCallback)
{
    const Eigen::MatrixXd x = randomFeatures(2000, 4, 7);
    int calls = 0;
    EXPECT_THROW(FrameSimilarity::compute(x, 100, {}, [&](double) { return ++calls < 3; }), OperationCancelled);
    EXPECT_EQ(calls, 3);
    double last = -1.0;
    FrameSimilarity::compute(x, 100, {}, [&](double f) {
        EXPECT_GE(f, last);
        last = f;
        return true;
    });
    EXPECT_DOUBLE_EQ(last, 1.0);
}

} // namespace
} // namespace motioncuts
