// SPDX-License-Identifier: MIT
#include "core/segment/contiguous_segments.h"

#include "random_graphs.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace motioncuts {
namespace {

TEST(ContiguousSegments, RunsOfEqualLabelBecomeSegments)
{
    const BandedMatrix w = test::randomBandedGraph(9, 2, 1);
    const ContiguousSegments s = ContiguousSegments::fromFrameLabels(w, {4, 4, 2, 2, 2, 4, 4, 7, 7}, 1);
    EXPECT_EQ(s.cuts, (std::vector<int>{2, 5, 7}));
    EXPECT_EQ(s.labels, (std::vector<int>{0, 1, 0, 2})); // renumbered by first appearance
}

TEST(ContiguousSegments, ShortRunJoinsItsMoreStronglyConnectedNeighbour)
{
    // Frames 0-9 block A, 10-19 block B; the short run 10-11 is inside B's block.
    const BandedMatrix w = test::blockGraph(test::contiguousBlocks({10, 10}), 5, 1.0, 0.1, 0.0, 1);
    std::vector<int> labels(20, 0);
    for (int f = 10; f < 12; ++f) labels[std::size_t(f)] = 2;
    for (int f = 12; f < 20; ++f) labels[std::size_t(f)] = 1;
    const ContiguousSegments s = ContiguousSegments::fromFrameLabels(w, labels, 3);
    EXPECT_EQ(s.cuts, std::vector<int>{10});
    EXPECT_EQ(s.labels, (std::vector<int>{0, 1}));
}

TEST(ContiguousSegments, MergingCanJoinRunsOfTheSameLabel)
{
    const BandedMatrix w = test::blockGraph(std::vector<int>(15, 0), 4, 1.0, 1.0, 0.0, 1);
    const ContiguousSegments s = ContiguousSegments::fromFrameLabels(w, {0, 0, 0, 0, 0, 0, 1, 0, 0, 0, 0, 0, 0, 0, 0}, 2);
    EXPECT_TRUE(s.cuts.empty());
    EXPECT_EQ(s.labels, std::vector<int>{0});
}

TEST(ContiguousSegments, NoRunShorterThanTheMinimumRemains)
{
    std::mt19937 rng(4);
    std::vector<int> labels(200);
    for (int& l : labels) l = int(rng() % 3);
    const BandedMatrix w = test::randomBandedGraph(200, 6, 4);
    const ContiguousSegments s = ContiguousSegments::fromFrameLabels(w, labels, 8);
    int previous = 0;
    for (int c : s.cuts) {
        EXPECT_GE(c - previous, 8);
        previous = c;
    }
    EXPECT_GE(200 - previous, 8);
    ASSERT_EQ(s.labels.size(), s.cuts.size() + 1);
    for (std::size_t i = 1; i < s.labels.size(); ++i)
        EXPECT_NE(s.labels[i], s.labels[i - 1]);
}

TEST(ContiguousSegments, RejectsBadArguments)
{
    const BandedMatrix w = test::randomBandedGraph(5, 2, 1);
    EXPECT_THROW(ContiguousSegments::fromFrameLabels(w, {0, 0, 0}, 1), std::invalid_argument);
    EXPECT_THROW(ContiguousSegments::fromFrameLabels(w, {0, 0, 0, 0, 0}, 0), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
