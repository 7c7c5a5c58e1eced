// SPDX-License-Identifier: MIT
#include "core/segment/exact_ncut.h"

#include "core/segment/ncut_value.h"
#include "random_graphs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace motioncuts {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

double bruteForceOptimum(const BandedMatrix& w, int k, int minLen, int maxLen = 0)
{
    double best = kInf;
    test::forEachContiguousPartition(w.size(), k, minLen, maxLen, [&](const std::vector<int>& cuts) {
        best = std::min(best, test::denseNcut(w, test::labelsOfCuts(w.size(), cuts)));
    });
    return best;
}

TEST(ExactNcut, MatchesBruteForceOnSmallRandomGraphs)
{
    int cases = 0;
    for (unsigned seed = 1; seed <= 40; ++seed) {
        std::mt19937 rng(seed);
        const int n = 2 + int(rng() % 13); // 2..14
        const int band = 1 + int(rng() % unsigned(n));
        const BandedMatrix w = test::randomBandedGraph(n, band, seed, 0.1 * double(seed % 4));
        for (int minLen = 1; minLen <= 3; ++minLen) {
            const int maxK = std::min(5, n / minLen);
            if (maxK < 1)
                continue;
            ExactNcutParams params;
            params.minSegmentFrames = minLen;
            const ExactNcutSolution solution = ExactNcut::solve(w, maxK, params);
            ASSERT_EQ(solution.optimalNcutPerK.size(), std::size_t(maxK));
            for (int k = 1; k <= maxK; ++k) {
                const double expected = bruteForceOptimum(w, k, minLen);
                EXPECT_NEAR(solution.optimalNcutPerK[std::size_t(k - 1)], expected, 1e-9)
                    << "seed " << seed << " n " << n << " band " << band << " k " << k << " min " << minLen;
                const std::vector<int>& cuts = solution.cutsPerK[std::size_t(k - 1)];
                ASSERT_EQ(cuts.size(), std::size_t(k - 1));
                EXPECT_NEAR(contiguousNcutValue(w, cuts), expected, 1e-9);
                const Segmentation s = ExactNcut::segment(w, k, params);
                EXPECT_NEAR(s.ncutValue, expected, 1e-9);
                EXPECT_EQ(s.cuts, cuts);
                ++cases;
            }
        }
    }
    EXPECT_GT(cases, 100);
}

TEST(ExactNcut, RespectsMinimumSegmentLength)
{
    const BandedMatrix w = test::randomBandedGraph(120, 15, 5);
    ExactNcutParams params;
    params.minSegmentFrames = 17;
    const Segmentation s = ExactNcut::segment(w, 6, params);
    ASSERT_EQ(s.cuts.size(), 5u);
    int previous = 0;
    for (int c : s.cuts) {
        EXPECT_GE(c - previous, 17);
        previous = c;
    }
    EXPECT_GE(120 - previous, 17);
    EXPECT_EQ(s.labels, (std::vector<int>{0, 1, 2, 3, 4, 5}));
    EXPECT_EQ(s.status, SegmentationStatus::Ok);
}

TEST(ExactNcut, MaximumSegmentLengthSolvesTheRestrictedProblemExactly)
{
    for (unsigned seed = 1; seed <= 10; ++seed) {
        const BandedMatrix w = test::randomBandedGraph(13, 4, seed);
        ExactNcutParams params;
        params.maxSegmentFrames = 5;
        const Segmentation s = ExactNcut::segment(w, 4, params);
        EXPECT_NEAR(s.ncutValue, bruteForceOptimum(w, 4, 1, 5), 1e-9) << seed;
    }
}

// Reference DP with no pruning and no band tricks: each segment's cut is its volume minus
// its within weight, grown one frame at a time from the definition.
std::vector<double> referenceOptima(const BandedMatrix& w, int maxK, int minLen)
{
    const int n = w.size();
    const std::vector<double> degree = w.rowSums();
    std::vector<std::vector<double>> cost(std::size_t(n) + 1, std::vector<double>(std::size_t(n) + 1, kInf));
    for (int s = 0; s < n; ++s) {
        double vol = 0.0, within = 0.0;
        for (int e = s + 1; e <= n; ++e) {
            const int f = e - 1; // frame added
            vol += degree[std::size_t(f)];
            within += w(f, f);
            for (int i = std::max(s, f - w.bandwidth()); i < f; ++i)
                within += 2.0 * w(i, f);
            if (e - s >= minLen)
                cost[std::size_t(s)][std::size_t(e)] = (vol - within) / vol;
        }
    }
    std::vector<double> optima;
    std::vector<double> f(std::size_t(n) + 1, kInf), g;
    for (int e = minLen; e <= n; ++e)
        f[std::size_t(e)] = cost[0][std::size_t(e)];
    optima.push_back(f[std::size_t(n)]);
    for (int layer = 2; layer <= maxK; ++layer) {
        g.assign(std::size_t(n) + 1, kInf);
        for (int e = 1; e <= n; ++e)
            for (int s = 1; s + minLen <= e; ++s)
                g[std::size_t(e)] = std::min(g[std::size_t(e)], f[std::size_t(s)] + cost[std::size_t(s)][std::size_t(e)]);
        f.swap(g);
        optima.push_back(f[std::size_t(n)]);
    }
    return optima;
}

TEST(ExactNcut, PrunedSearchMatchesAnUnprunedReferenceOnBlockGraphs)
{
    for (unsigned seed = 1; seed <= 4; ++seed) {
        std::mt19937 rng(seed);
        std::vector<int> lengths;
        int n = 0;
        while (n < 200) {
            lengths.push_back(10 + int(rng() % 40));
            n += lengths.back();
        }
        const BandedMatrix w = test::blockGraph(test::contiguousBlocks(lengths), 12 + int(seed) * 5, 1.0, 0.2, 0.5, seed);
        ExactNcutParams params;
        params.minSegmentFrames = 3;
        const ExactNcutSolution solution = ExactNcut::solve(w, 7, params);
        const std::vector<double> reference = referenceOptima(w, 7, 3);
        for (int k = 1; k <= 7; ++k)
            EXPECT_NEAR(solution.optimalNcutPerK[std::size_t(k - 1)], reference[std::size_t(k - 1)], 1e-9) << seed << " k " << k;
    }
}

TEST(ExactNcut, PrunedSearchMatchesAnUnprunedReferenceOnLongRandomGraphs)
{
    // A narrow band makes almost every candidate segment "long", where the block pruning acts.
    for (unsigned seed = 1; seed <= 3; ++seed) {
        const BandedMatrix w = test::randomBandedGraph(500, 3 + int(seed) * 2, seed, 0.2);
        for (int minLen : {1, 7}) {
            ExactNcutParams params;
            params.minSegmentFrames = minLen;
            const ExactNcutSolution solution = ExactNcut::solve(w, 9, params);
            const std::vector<double> reference = referenceOptima(w, 9, minLen);
            for (int k = 1; k <= 9; ++k)
                EXPECT_NEAR(solution.optimalNcutPerK[std::size_t(k - 1)], reference[std::size_t(k - 1)], 1e-9)
                    << seed << " min " << minLen << " k " << k;
        }
    }
}

TEST(ExactNcut, PrunedSearchMatchesAnUnprunedReferenceOnWideBands)
{
    // A wide band makes most candidate segments "short": the within-run window (moved several
    // ends at a time from tiles of W's columns) and the pruned short-run scan do the work. Sizes
    // straddle the tile and group widths, and a full band (b = N - 1) is included.
    struct Case { int n, band; unsigned seed; double decay; };
    for (const Case c : {Case{400, 150, 1, 0.01}, Case{333, 332, 2, 0.0}, Case{259, 67, 3, 0.05}, Case{130, 129, 4, 0.02}}) {
        const BandedMatrix w = test::randomBandedGraph(c.n, c.band, c.seed, c.decay);
        for (int minLen : {1, 5}) {
            ExactNcutParams params;
            params.minSegmentFrames = minLen;
            const ExactNcutSolution solution = ExactNcut::solve(w, 8, params);
            const std::vector<double> reference = referenceOptima(w, 8, minLen);
            for (int k = 1; k <= 8; ++k) {
                EXPECT_NEAR(solution.optimalNcutPerK[std::size_t(k - 1)], reference[std::size_t(k - 1)], 1e-9)
                    << "n " << c.n << " band " << c.band << " min " << minLen << " k " << k;
                EXPECT_NEAR(contiguousNcutValue(w, solution.cutsPerK[std::size_t(k - 1)]), reference[std::size_t(k - 1)], 1e-9);
            }
        }
    }
}

TEST(ExactNcut, PrunedSearchMatchesAnUnprunedReferenceOnPlantedBlocksWithAWideBand)
{
    // Planted behaviours give F and the short-run costs the structure that lets blocks of
    // starts be skipped (the bounds are tight near the optimum).
    const std::vector<int> lengths = {70, 45, 90, 60, 85};
    const BandedMatrix w = test::blockGraph(test::contiguousBlocks(lengths), 200, 1.0, 0.2, 0.4, 11);
    ExactNcutParams params;
    params.minSegmentFrames = 10;
    const ExactNcutSolution solution = ExactNcut::solve(w, 7, params);
    const std::vector<double> reference = referenceOptima(w, 7, 10);
    for (int k = 1; k <= 7; ++k)
        EXPECT_NEAR(solution.optimalNcutPerK[std::size_t(k - 1)], reference[std::size_t(k - 1)], 1e-9) << k;
    EXPECT_EQ(solution.cutsPerK[4], (std::vector<int>{70, 115, 205, 265}));
}

/// Optimal Ncut per number of segments, O(maxK N^2) time and O(N) memory, for long graphs of
/// a narrow band: cut([s, e)) = cross(s) + cross(e) - 2 J(s, e), J summed directly (it is
/// zero once e - s >= the bandwidth), vol from prefix sums of the degrees.
std::vector<double> narrowBandReferenceOptima(const BandedMatrix& w, int maxK, int minLen)
{
    const int n = w.size(), b = w.bandwidth();
    std::vector<double> D(std::size_t(n) + 1, 0.0), cross(std::size_t(n) + 1, 0.0);
    for (int i = 0; i < n; ++i) {
        double degree = 0.0;
        for (int j = std::max(0, i - b); j <= std::min(n - 1, i + b); ++j)
            degree += w(i, j);
        D[std::size_t(i) + 1] = D[std::size_t(i)] + degree;
    }
    for (int c = 1; c < n; ++c)
        for (int i = std::max(0, c - b); i < c; ++i)
            for (int j = c; j <= std::min(n - 1, i + b); ++j)
                cross[std::size_t(c)] += w(i, j);
    auto cost = [&](int s, int e) {
        double J = 0.0;
        for (int i = std::max(0, e - b); i < s; ++i)
            for (int j = e; j <= std::min(n - 1, i + b); ++j)
                J += w(i, j);
        return (cross[std::size_t(s)] + cross[std::size_t(e)] - 2.0 * J) / (D[std::size_t(e)] - D[std::size_t(s)]);
    };
    std::vector<double> optima, f(std::size_t(n) + 1, kInf), g;
    for (int e = minLen; e <= n; ++e)
        f[std::size_t(e)] = cost(0, e);
    optima.push_back(f[std::size_t(n)]);
    for (int layer = 2; layer <= maxK; ++layer) {
        g.assign(std::size_t(n) + 1, kInf);
        for (int e = 1; e <= n; ++e)
            for (int s = (layer - 1) * minLen; s + minLen <= e; ++s)
                if (f[std::size_t(s)] < kInf)
                    g[std::size_t(e)] = std::min(g[std::size_t(e)], f[std::size_t(s)] + cost(s, e));
        f.swap(g);
        optima.push_back(f[std::size_t(n)]);
    }
    return optima;
}

TEST(ExactNcut, PrunedSearchMatchesAReferenceAcrossManySuperBlocks)
{
    // 9,000 frames: three super-blocks of 4,096 starts, which the long-run scan bounds before
    // their blocks (planted behaviours make far starts skippable); the Ncut objective.
    const std::vector<int> lengths = {1800, 2500, 1400, 2100, 1200};
    const BandedMatrix w = test::blockGraph(test::contiguousBlocks(lengths), 8, 1.0, 0.3, 0.4, 5);
    ExactNcutParams params;
    params.minSegmentFrames = 30;
    const ExactNcutSolution solution = ExactNcut::solve(w, 5, params);
    const std::vector<double> reference = narrowBandReferenceOptima(w, 5, 30);
    for (int k = 1; k <= 5; ++k) {
        EXPECT_NEAR(solution.optimalNcutPerK[std::size_t(k - 1)], reference[std::size_t(k - 1)],
                    1e-9 * reference[std::size_t(k - 1)]) << "k " << k;
        EXPECT_NEAR(contiguousNcutValue(w, solution.cutsPerK[std::size_t(k - 1)]), reference[std::size_t(k - 1)],
                    1e-9 * reference[std::size_t(k - 1)]) << "k " << k;
    }
    EXPECT_EQ(solution.cutsPerK[4], (std::vector<int>{1800, 4300, 5700, 7800}));
}

TEST(ExactNcut, RecoversPlantedContiguousBlocks)
{
    const std::vector<int> lengths = {40, 25, 60, 35};
    const BandedMatrix w = test::blockGraph(test::contiguousBlocks(lengths), 30, 1.0, 0.05, 0.1, 9);
    const Segmentation s = ExactNcut::segment(w, 4);
    EXPECT_EQ(s.cuts, (std::vector<int>{40, 65, 125}));
}

TEST(ExactNcut, SingleSegmentHasNoCutsAndZeroNcut)
{
    const Segmentation s = ExactNcut::segment(test::randomBandedGraph(30, 5, 1), 1);
    EXPECT_TRUE(s.cuts.empty());
    EXPECT_EQ(s.labels, std::vector<int>{0});
    EXPECT_DOUBLE_EQ(s.ncutValue, 0.0);
}

TEST(ExactNcut, OptimalNcutIsInfiniteWhenKSegmentsCannotCoverTheClip)
{
    ExactNcutParams params;
    params.maxSegmentFrames = 10;
    const ExactNcutSolution solution = ExactNcut::solve(test::randomBandedGraph(30, 5, 2), 4, params);
    EXPECT_TRUE(std::isinf(solution.optimalNcutPerK[0]));
    EXPECT_TRUE(std::isinf(solution.optimalNcutPerK[1]));
    EXPECT_TRUE(solution.cutsPerK[1].empty());
    EXPECT_TRUE(std::isfinite(solution.optimalNcutPerK[2]));
    EXPECT_TRUE(std::isfinite(solution.optimalNcutPerK[3]));
}

TEST(ExactNcut, RejectsImpossibleRequests)
{
    const BandedMatrix w = test::randomBandedGraph(20, 3, 1);
    EXPECT_THROW(ExactNcut::segment(w, 0), std::invalid_argument);
    EXPECT_THROW(ExactNcut::segment(w, 21), std::invalid_argument);
    ExactNcutParams params;
    params.minSegmentFrames = 5;
    EXPECT_THROW(ExactNcut::segment(w, 5, params), std::invalid_argument);
    EXPECT_NO_THROW(ExactNcut::segment(w, 4, params));
    params.minSegmentFrames = 0;
    EXPECT_THROW(ExactNcut::segment(w, 2, params), std::invalid_argument);
    params = {};
    params.maxSegmentFrames = 4;
    EXPECT_THROW(ExactNcut::segment(w, 4, params), std::invalid_argument); // 4 * 4 < 20
    try {
        ExactNcutParams p;
        p.minSegmentFrames = 5;
        ExactNcut::segment(w, 5, p);
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("N = 20"), std::string::npos) << e.what();
    }
}

// --- cut windows (refinement of cuts found on another graph) --------------------------------

TEST(ExactNcut, CutWindowsSolveTheRestrictedProblemExactly)
{
    int cases = 0;
    for (unsigned seed = 1; seed <= 60; ++seed) {
        std::mt19937 rng(seed);
        const int n = 6 + int(rng() % 12); // 6..17
        const BandedMatrix w = test::randomBandedGraph(n, 1 + int(rng() % unsigned(n)), seed, 0.05 * double(seed % 3));
        const int k = 2 + int(rng() % 3);
        const int minLen = 1 + int(rng() % 2);
        if (k * minLen > n)
            continue;
        // Random windows around increasing centres, possibly overlapping or infeasible.
        ExactNcutParams params;
        params.minSegmentFrames = minLen;
        for (int c = 1; c < k; ++c) {
            const int centre = std::clamp(c * n / k + int(rng() % 3) - 1, 1, n - 1);
            const int radius = int(rng() % 4);
            params.cutWindows.emplace_back(std::max(1, centre - radius), std::min(n - 1, centre + radius));
        }
        double expected = kInf;
        std::vector<int> expectedCuts;
        test::forEachContiguousPartition(n, k, minLen, 0, [&](const std::vector<int>& cuts) {
            for (std::size_t c = 0; c < cuts.size(); ++c)
                if (cuts[c] < params.cutWindows[c].first || cuts[c] > params.cutWindows[c].second)
                    return;
            const double v = test::denseNcut(w, test::labelsOfCuts(n, cuts));
            if (v < expected) {
                expected = v;
                expectedCuts = cuts;
            }
        });
        const Segmentation s = ExactNcut::segment(w, k, params);
        if (!std::isfinite(expected)) {
            EXPECT_FALSE(std::isfinite(s.ncutValue)) << "seed " << seed << ": no partition fits the windows";
            continue;
        }
        ASSERT_EQ(s.cuts.size(), std::size_t(k - 1)) << "seed " << seed;
        EXPECT_NEAR(s.ncutValue, expected, 1e-9) << "seed " << seed;
        EXPECT_NEAR(contiguousNcutValue(w, s.cuts), expected, 1e-9) << "seed " << seed;
        for (std::size_t c = 0; c < s.cuts.size(); ++c) {
            EXPECT_GE(s.cuts[c], params.cutWindows[c].first) << "seed " << seed;
            EXPECT_LE(s.cuts[c], params.cutWindows[c].second) << "seed " << seed;
        }
        ++cases;
    }
    EXPECT_GT(cases, 30);
}

TEST(ExactNcut, CutWindowsSpanningTheClipGiveTheUnrestrictedOptimum)
{
    for (unsigned seed = 1; seed <= 10; ++seed) {
        const BandedMatrix w = test::randomBandedGraph(300, 40, seed, 0.02);
        ExactNcutParams params;
        params.minSegmentFrames = 10;
        const Segmentation free = ExactNcut::segment(w, 5, params);
        params.cutWindows.assign(4, {1, 299});
        const Segmentation windowed = ExactNcut::segment(w, 5, params);
        EXPECT_EQ(windowed.cuts, free.cuts) << seed;
        EXPECT_DOUBLE_EQ(windowed.ncutValue, free.ncutValue) << seed;
    }
}

TEST(ExactNcut, CutWindowsMustFitTheRequest)
{
    const BandedMatrix w = test::randomBandedGraph(20, 3, 1);
    ExactNcutParams params;
    params.cutWindows = {{3, 6}};
    EXPECT_THROW(ExactNcut::segment(w, 3, params), std::invalid_argument); // K - 1 = 2 windows needed
    params.cutWindows = {{0, 6}};
    EXPECT_THROW(ExactNcut::segment(w, 2, params), std::invalid_argument); // a cut at 0 is no cut
    params.cutWindows = {{5, 20}};
    EXPECT_THROW(ExactNcut::segment(w, 2, params), std::invalid_argument); // nor one at N
    params.cutWindows = {{7, 6}};
    EXPECT_THROW(ExactNcut::segment(w, 2, params), std::invalid_argument); // empty
    params.cutWindows = {{6, 6}};
    EXPECT_EQ(ExactNcut::segment(w, 2, params).cuts, std::vector<int>{6});
}

using Objective = ExactNcutParams::Objective;
constexpr Objective kNewObjectives[] = {Objective::NullNormalizedCut, Objective::ExcessCut, Objective::KernelKMeans};

// The objectives from their definitions, on the dense matrix: the null graph is
// W0(i, j) = m(|i - j|) with m(d) the mean of W's d-th diagonal, kept within the band.
struct DenseObjective {
    const BandedMatrix& w;
    Objective objective;
    std::vector<double> m;

    DenseObjective(const BandedMatrix& matrix, Objective o)
        : w(matrix)
        , objective(o)
    {
        const int n = w.size();
        for (int d = 0; d <= std::min(w.bandwidth(), n - 1); ++d) {
            double sum = 0.0;
            for (int i = 0; i + d < n; ++i)
                sum += w(i, i + d);
            m.push_back(sum / double(n - d));
        }
    }
    double null(int i, int j) const
    {
        const int d = std::abs(i - j);
        return d < int(m.size()) ? m[std::size_t(d)] : 0.0;
    }
    double segmentCost(int s, int e) const
    {
        const int n = w.size();
        double cut = 0.0, cut0 = 0.0, assoc = 0.0, diag = 0.0;
        for (int i = s; i < e; ++i) {
            diag += w(i, i);
            for (int j = 0; j < n; ++j) {
                const double x = i <= j ? w(i, j) : w(j, i);
                if (j >= s && j < e) {
                    assoc += x;
                } else {
                    cut += x;
                    cut0 += null(i, j);
                }
            }
        }
        if (objective == Objective::NullNormalizedCut)
            return cut0 > 0.0 ? cut / cut0 : 0.0;
        if (objective == Objective::ExcessCut)
            return cut - cut0;
        return diag - assoc / double(e - s);
    }
    double value(const std::vector<int>& cuts) const
    {
        double total = 0.0;
        int s = 0;
        for (std::size_t c = 0; c <= cuts.size(); ++c) {
            const int e = c < cuts.size() ? cuts[c] : w.size();
            total += segmentCost(s, e);
            s = e;
        }
        return total;
    }
};

TEST(ExactNcut, EveryObjectiveMatchesBruteForceOnSmallRandomGraphs)
{
    int cases = 0;
    for (const Objective objective : kNewObjectives) {
        for (unsigned seed = 1; seed <= 30; ++seed) {
            std::mt19937 rng(seed);
            const int n = 2 + int(rng() % 11); // 2..12
            const int band = 1 + int(rng() % unsigned(n));
            const BandedMatrix w = test::randomBandedGraph(n, band, seed, 0.1 * double(seed % 4));
            const DenseObjective dense(w, objective);
            for (int minLen = 1; minLen <= 3; ++minLen) {
                const int maxK = std::min(5, n / minLen);
                if (maxK < 1)
                    continue;
                ExactNcutParams params;
                params.objective = objective;
                params.minSegmentFrames = minLen;
                const ExactNcutSolution solution = ExactNcut::solve(w, maxK, params);
                for (int k = 1; k <= maxK; ++k) {
                    double expected = kInf;
                    test::forEachContiguousPartition(n, k, minLen, 0, [&](const std::vector<int>& cuts) {
                        expected = std::min(expected, dense.value(cuts));
                    });
                    EXPECT_NEAR(solution.optimalNcutPerK[std::size_t(k - 1)], expected, 1e-9)
                        << int(objective) << " seed " << seed << " n " << n << " band " << band << " k " << k;
                    const std::vector<int>& cuts = solution.cutsPerK[std::size_t(k - 1)];
                    ASSERT_EQ(cuts.size(), std::size_t(k - 1));
                    EXPECT_NEAR(dense.value(cuts), expected, 1e-9);
                    ++cases;
                }
            }
        }
    }
    EXPECT_GT(cases, 150);
}

// Reference DP over every start, costs from the dense definitions.
std::vector<double> denseReferenceOptima(const BandedMatrix& w, Objective objective, int maxK, int minLen)
{
    const int n = w.size();
    const DenseObjective dense(w, objective);
    std::vector<std::vector<double>> cost(std::size_t(n) + 1, std::vector<double>(std::size_t(n) + 1, kInf));
    for (int s = 0; s < n; ++s)
        for (int e = s + minLen; e <= n; ++e)
            cost[std::size_t(s)][std::size_t(e)] = dense.segmentCost(s, e);
    std::vector<double> optima;
    std::vector<double> f(std::size_t(n) + 1, kInf), g;
    for (int e = minLen; e <= n; ++e)
        f[std::size_t(e)] = cost[0][std::size_t(e)];
    optima.push_back(f[std::size_t(n)]);
    for (int layer = 2; layer <= maxK; ++layer) {
        g.assign(std::size_t(n) + 1, kInf);
        for (int e = 1; e <= n; ++e)
            for (int s = 1; s + minLen <= e; ++s)
                g[std::size_t(e)] = std::min(g[std::size_t(e)], f[std::size_t(s)] + cost[std::size_t(s)][std::size_t(e)]);
        f.swap(g);
        optima.push_back(f[std::size_t(n)]);
    }
    return optima;
}

TEST(ExactNcut, EveryObjectiveMatchesAReferenceOnLongGraphs)
{
    // Narrow bands: most runs are "long", where the null cut's block pruning acts.
    for (const Objective objective : kNewObjectives) {
        for (unsigned seed = 1; seed <= 2; ++seed) {
            const BandedMatrix w = test::randomBandedGraph(220, 3 + int(seed) * 4, seed, 0.2);
            for (int minLen : {1, 6}) {
                ExactNcutParams params;
                params.objective = objective;
                params.minSegmentFrames = minLen;
                const ExactNcutSolution solution = ExactNcut::solve(w, 6, params);
                const std::vector<double> reference = denseReferenceOptima(w, objective, 6, minLen);
                for (int k = 1; k <= 6; ++k)
                    EXPECT_NEAR(solution.optimalNcutPerK[std::size_t(k - 1)], reference[std::size_t(k - 1)], 1e-8)
                        << int(objective) << " seed " << seed << " min " << minLen << " k " << k;
            }
        }
    }
}

TEST(ExactNcut, EveryObjectiveMatchesAReferenceOnWideBands)
{
    // Most runs "short" (band > tile width, N not a multiple of the group of ends).
    for (const Objective objective : kNewObjectives) {
        const BandedMatrix w = test::randomBandedGraph(143, 70, 5, 0.02);
        for (int minLen : {1, 4}) {
            ExactNcutParams params;
            params.objective = objective;
            params.minSegmentFrames = minLen;
            const ExactNcutSolution solution = ExactNcut::solve(w, 5, params);
            const std::vector<double> reference = denseReferenceOptima(w, objective, 5, minLen);
            for (int k = 1; k <= 5; ++k)
                EXPECT_NEAR(solution.optimalNcutPerK[std::size_t(k - 1)], reference[std::size_t(k - 1)], 1e-8)
                    << int(objective) << " min " << minLen << " k " << k;
        }
    }
}

TEST(ExactNcut, EveryObjectiveRecoversPlantedContiguousBlocks)
{
    const std::vector<int> lengths = {40, 25, 60, 35};
    const BandedMatrix w = test::blockGraph(test::contiguousBlocks(lengths), 30, 1.0, 0.05, 0.1, 9);
    for (const Objective objective : kNewObjectives) {
        ExactNcutParams params;
        params.objective = objective;
        EXPECT_EQ(ExactNcut::segment(w, 4, params).cuts, (std::vector<int>{40, 65, 125})) << int(objective);
    }
}

TEST(ExactNcut, CancelsThroughTheProgressCallback)
{
    const BandedMatrix w = test::randomBandedGraph(2000, 20, 3);
    int calls = 0;
    const Segmentation s = ExactNcut::segment(w, 5, {}, [&](double) { return ++calls < 4; });
    EXPECT_EQ(s.status, SegmentationStatus::Cancelled);
    EXPECT_TRUE(s.cuts.empty());
    EXPECT_TRUE(s.labels.empty());
    EXPECT_EQ(calls, 4);
}

} // namespace
} // namespace motioncuts
