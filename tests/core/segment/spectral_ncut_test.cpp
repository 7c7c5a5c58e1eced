// SPDX-License-Identifier: MIT
#include "core/segment/spectral_ncut.h"

#include "core/segment/exact_ncut.h"
#include "core/segment/ncut_value.h"
#include "random_graphs.h"

#include <gtest/gtest.h>

#include <Eigen/QR>

#include <map>
#include <stdexcept>

namespace motioncuts {
namespace {

// ||A v - lambda v|| for A = D^-1/2 W D^-1/2, computed with the dense definition.
double residual(const BandedMatrix& w, const Eigen::VectorXd& v, double lambda)
{
    const int n = w.size();
    const std::vector<double> d = w.rowSums();
    Eigen::VectorXd av = Eigen::VectorXd::Zero(n);
    for (int i = 0; i < n; ++i)
        for (int j = std::max(0, i - w.bandwidth()); j <= std::min(n - 1, i + w.bandwidth()); ++j)
            av[i] += w(i, j) / std::sqrt(d[std::size_t(i)] * d[std::size_t(j)]) * v[j];
    return (av - lambda * v).norm();
}

TEST(SpectralNcut, LanczosEigenpairsHaveSmallResiduals)
{
    const BandedMatrix w = test::blockGraph(test::contiguousBlocks({120, 90, 150, 80}), 40, 1.0, 0.1, 0.3, 2);
    const SpectralEmbedding e = SpectralNcut::embed(w, 4);
    ASSERT_EQ(e.status, SegmentationStatus::Ok);
    ASSERT_EQ(e.eigenvectors.cols(), 4);
    EXPECT_NEAR(e.eigenvalues[0], 1.0, 1e-8); // D^1/2 1 is always an eigenvector
    for (int c = 0; c < 4; ++c) {
        EXPECT_NEAR(e.eigenvectors.col(c).norm(), 1.0, 1e-9);
        EXPECT_LT(residual(w, e.eigenvectors.col(c), e.eigenvalues[c]), 1e-6) << c;
        if (c > 0) {
            EXPECT_LE(e.eigenvalues[c], e.eigenvalues[c - 1] + 1e-12);
        }
    }
}

TEST(SpectralNcut, DenseAndLanczosAgreeOnEigenvalues)
{
    const BandedMatrix w = test::randomBandedGraph(300, 25, 4, 0.05);
    SpectralNcutParams dense;
    dense.denseBelow = 1000;
    SpectralNcutParams lanczos;
    lanczos.denseBelow = 0;
    const SpectralEmbedding a = SpectralNcut::embed(w, 5, dense);
    const SpectralEmbedding b = SpectralNcut::embed(w, 5, lanczos);
    ASSERT_EQ(b.eigenvalues.size(), 5);
    for (int c = 0; c < 5; ++c) {
        EXPECT_NEAR(a.eigenvalues[c], b.eigenvalues[c], 1e-8);
        EXPECT_LT(residual(w, a.eigenvectors.col(c), a.eigenvalues[c]), 1e-8);
    }
}

TEST(SpectralNcut, RecoversPlantedBlocksUpToPermutation)
{
    const std::vector<int> lengths = {150, 100, 200, 120, 130};
    const BandedMatrix w = test::blockGraph(test::contiguousBlocks(lengths), 60, 1.0, 0.05, 0.2, 3);
    const Segmentation s = SpectralNcut::segment(w, 5);
    EXPECT_EQ(s.status, SegmentationStatus::Ok);
    EXPECT_EQ(s.cuts, (std::vector<int>{150, 250, 450, 570}));
    ASSERT_EQ(s.labels.size(), 5u);
    std::map<int, int> seen;
    for (int l : s.labels)
        ++seen[l];
    EXPECT_EQ(seen.size(), 5u); // five distinct clusters, one per block
    EXPECT_NEAR(s.ncutValue, contiguousNcutValue(w, s.cuts), 1e-12);
}

TEST(SpectralNcut, RecurringBehaviourGetsTheSameLabel)
{
    // Block pattern A B A: the first and last block are similar to each other (but beyond the band).
    std::vector<int> blockOf = test::contiguousBlocks({100, 100, 100});
    for (int& b : blockOf)
        if (b == 2) b = 0;
    const BandedMatrix w = test::blockGraph(blockOf, 250, 1.0, 0.02, 0.1, 5);
    const Segmentation s = SpectralNcut::segment(w, 2);
    ASSERT_EQ(s.cuts.size(), 2u);
    EXPECT_NEAR(s.cuts[0], 100, 2);
    EXPECT_NEAR(s.cuts[1], 200, 2);
    ASSERT_EQ(s.labels.size(), 3u);
    EXPECT_EQ(s.labels[0], s.labels[2]);
    EXPECT_NE(s.labels[0], s.labels[1]);
}

TEST(SpectralNcut, SegmentsAreContiguousAndRespectTheMinimumLength)
{
    for (unsigned seed = 1; seed <= 6; ++seed) {
        const BandedMatrix w = test::randomBandedGraph(400, 30, seed, 0.02);
        SpectralNcutParams params;
        params.minSegmentFrames = 25;
        const Segmentation s = SpectralNcut::segment(w, 6, params);
        ASSERT_EQ(s.labels.size(), s.cuts.size() + 1);
        int previous = 0;
        for (std::size_t i = 0; i < s.cuts.size(); ++i) {
            EXPECT_GE(s.cuts[i] - previous, 25) << seed;
            EXPECT_NE(s.labels[i], s.labels[i + 1]); // runs of equal label are one segment
            previous = s.cuts[i];
        }
        if (!s.cuts.empty()) {
            EXPECT_GE(400 - previous, 25);
        }
    }
}

TEST(SpectralNcut, ExactIsNeverWorseOnTheNcutValue)
{
    for (unsigned seed = 1; seed <= 8; ++seed) {
        const BandedMatrix random = test::randomBandedGraph(250, 20, seed, 0.05);
        const BandedMatrix blocks = test::blockGraph(test::contiguousBlocks({60, 40, 80, 70}), 30, 1.0, 0.2, 0.8, seed);
        for (const BandedMatrix* w : {&random, &blocks}) {
            const Segmentation spectral = SpectralNcut::segment(*w, 4);
            const int segments = int(spectral.cuts.size()) + 1;
            if (segments > w->size())
                continue;
            // Compare like with like: the best contiguous partition into as many segments.
            const Segmentation exact = ExactNcut::segment(*w, segments);
            EXPECT_LE(exact.ncutValue, spectral.ncutValue + 1e-9) << seed;
        }
    }
}

TEST(SpectralNcut, GraphWithoutEdgesIsDegenerate)
{
    BandedMatrix w(50, 3);
    for (int i = 0; i < 50; ++i)
        w.upperRow(i)[0] = 1.0f;
    const Segmentation s = SpectralNcut::segment(w, 3);
    EXPECT_EQ(s.status, SegmentationStatus::Degenerate);
    EXPECT_TRUE(s.cuts.empty());
    EXPECT_FALSE(s.warnings.empty());
}

TEST(SpectralNcut, CancelsThroughTheProgressCallback)
{
    const BandedMatrix w = test::randomBandedGraph(3000, 30, 7, 0.05);
    int calls = 0;
    const Segmentation s = SpectralNcut::segment(w, 6, {}, [&](double) { return ++calls < 5; });
    EXPECT_EQ(s.status, SegmentationStatus::Cancelled);
    EXPECT_TRUE(s.cuts.empty());
    EXPECT_EQ(calls, 5);
}

TEST(SpectralNcut, RejectsBadArguments)
{
    const BandedMatrix w = test::randomBandedGraph(20, 3, 1);
    EXPECT_THROW(SpectralNcut::segment(w, 0), std::invalid_argument);
    EXPECT_THROW(SpectralNcut::segment(w, 21), std::invalid_argument);
    SpectralNcutParams p;
    p.minSegmentFrames = 0;
    EXPECT_THROW(SpectralNcut::segment(w, 2, p), std::invalid_argument);
}

TEST(SpectralNcut, DiscretisationSeparatesOrthogonalIndicators)
{
    // Scaled indicator vectors (what an ideal embedding looks like) rotated arbitrarily.
    Eigen::MatrixXd indicators = Eigen::MatrixXd::Zero(30, 3);
    for (int i = 0; i < 30; ++i)
        indicators(i, i / 10) = 1.0 + 0.1 * (i % 3);
    const Eigen::MatrixXd rotation = Eigen::MatrixXd::Random(3, 3).householderQr().householderQ();
    const std::vector<int> labels = SpectralNcut::discretise(indicators * rotation);
    for (int i = 0; i < 30; ++i)
        EXPECT_EQ(labels[std::size_t(i)], labels[std::size_t((i / 10) * 10)]);
    EXPECT_NE(labels[0], labels[10]);
    EXPECT_NE(labels[10], labels[20]);
    EXPECT_NE(labels[0], labels[20]);
}

} // namespace
} // namespace motioncuts
