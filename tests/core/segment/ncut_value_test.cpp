// SPDX-License-Identifier: MIT
#include "core/segment/ncut_value.h"

#include "random_graphs.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace motioncuts {
namespace {

TEST(NcutValue, MatchesTheDenseDefinitionForArbitraryLabels)
{
    for (unsigned seed = 1; seed <= 20; ++seed) {
        const int n = 10 + int(seed) * 3;
        const BandedMatrix w = test::randomBandedGraph(n, int(seed % 7) + 1, seed);
        std::mt19937 rng(seed);
        std::vector<int> labels(static_cast<std::size_t>(n));
        for (int& l : labels)
            l = int(rng() % 4);
        EXPECT_NEAR(ncutValue(w, labels), test::denseNcut(w, labels), 1e-9) << seed;
    }
}

TEST(NcutValue, ContiguousValueMatchesLabelsOfRuns)
{
    const BandedMatrix w = test::randomBandedGraph(40, 6, 3);
    const std::vector<int> cuts = {5, 17, 30};
    EXPECT_NEAR(contiguousNcutValue(w, cuts), test::denseNcut(w, test::labelsOfCuts(40, cuts)), 1e-9);
    EXPECT_DOUBLE_EQ(contiguousNcutValue(w, {}), 0.0);
}

TEST(NcutValue, ContiguousValueMatchesTheDenseDefinitionForAnyBandAndRunLengths)
{
    // Bands narrower and wider than the runs: a row's band may reach several later runs.
    for (unsigned seed = 1; seed <= 40; ++seed) {
        std::mt19937 rng(seed);
        const int n = 8 + int(rng() % 60);
        const BandedMatrix w = test::randomBandedGraph(n, 1 + int(rng() % 40), seed);
        std::vector<int> cuts;
        for (int c = 1 + int(rng() % 4); c < n; c += 1 + int(rng() % 9))
            cuts.push_back(c);
        EXPECT_NEAR(contiguousNcutValue(w, cuts), test::denseNcut(w, test::labelsOfCuts(n, cuts)), 1e-9) << seed;
    }
}

TEST(NcutValue, TwoDisconnectedHalvesCostNothing)
{
    const BandedMatrix w = test::blockGraph(test::contiguousBlocks({6, 6}), 4, 1.0, 0.0, 0.0, 1);
    EXPECT_DOUBLE_EQ(contiguousNcutValue(w, {6}), 0.0);
    EXPECT_GT(contiguousNcutValue(w, {5}), 0.0);
}

TEST(NcutValue, FrameLabelsFromCutsSpreadSegmentLabels)
{
    EXPECT_EQ(frameLabelsFromCuts(6, {2, 4}, {1, 0, 1}), (std::vector<int>{1, 1, 0, 0, 1, 1}));
    EXPECT_THROW(frameLabelsFromCuts(6, {2, 4}, {1, 0}), std::invalid_argument);
}

TEST(NcutValue, RejectsInvalidInput)
{
    const BandedMatrix w = test::randomBandedGraph(10, 2, 1);
    EXPECT_THROW(ncutValue(w, std::vector<int>(9, 0)), std::invalid_argument);
    EXPECT_THROW(ncutValue(w, std::vector<int>(10, -1)), std::invalid_argument);
    EXPECT_THROW(contiguousNcutValue(w, {0}), std::invalid_argument);
    EXPECT_THROW(contiguousNcutValue(w, {10}), std::invalid_argument);
    EXPECT_THROW(contiguousNcutValue(w, {4, 4}), std::invalid_argument);
    EXPECT_THROW(contiguousNcutValue(w, {6, 3}), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
