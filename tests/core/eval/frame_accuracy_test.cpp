// SPDX-License-Identifier: MIT
#include "core/eval/frame_accuracy.h"
#include "core/eval/label_contingency.h"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace motioncuts {
namespace {

// walk 1-100, run 101-200, walk 201-300 (1-based, inclusive).
GroundTruth walkRunWalk()
{
    GroundTruth t;
    t.frameCount = 300;
    t.segments = {{1, 100, "walk"}, {101, 200, "run"}, {201, 300, "walk"}};
    t.cuts = {{101, 101, 101}, {201, 201, 201}};
    return t;
}

TEST(FrameAccuracy, PerfectSegmentationWithRecurringLabel)
{
    EXPECT_DOUBLE_EQ(frameAccuracy({101, 201}, {5, 3, 5}, walkRunWalk()), 1.0);
}

TEST(FrameAccuracy, DistinctLabelsForARecurringClassLoseOneSegment)
{
    // One-to-one matching: only one of labels 0 and 2 can be "walk".
    EXPECT_DOUBLE_EQ(frameAccuracy({101, 201}, {0, 1, 2}, walkRunWalk()), 200.0 / 300.0);
}

TEST(FrameAccuracy, ShiftedCutsCostTheFramesBetween)
{
    EXPECT_DOUBLE_EQ(frameAccuracy({111, 191}, {0, 1, 0}, walkRunWalk()), 280.0 / 300.0);
}

TEST(FrameAccuracy, NoCutsMatchesTheLargestClass)
{
    EXPECT_DOUBLE_EQ(frameAccuracy({}, {0}, walkRunWalk()), 200.0 / 300.0);
}

TEST(FrameAccuracy, MoreReportedLabelsThanClasses)
{
    EXPECT_DOUBLE_EQ(frameAccuracy({51, 101, 201}, {0, 1, 2, 0}, walkRunWalk()), 250.0 / 300.0);
}

TEST(FrameAccuracy, EmptyTruthIsNaNAndBadInputThrows)
{
    EXPECT_TRUE(std::isnan(frameAccuracy({}, {0}, GroundTruth{})));
    EXPECT_THROW(frameAccuracy({101}, {0}, walkRunWalk()), std::invalid_argument);
    EXPECT_THROW(frameAccuracy({201, 101}, {0, 1, 2}, walkRunWalk()), std::invalid_argument);
    EXPECT_THROW(frameAccuracy({101}, {0, -1}, walkRunWalk()), std::invalid_argument);
}

} // namespace
} // namespace motioncuts

namespace motioncuts {
namespace {

GroundTruth walkJumpWalk()
{
    GroundTruth t;
    t.frameCount = 300;
    t.segments = {{1, 100, "walk"}, {101, 200, "jump"}, {201, 300, "walk"}};
    t.cuts = {{101, 101, 101}, {201, 201, 201}};
    return t;
}

TEST(AdjustedRandIndex, OneForTheSameGroupingWhateverTheNumbers)
{
    const GroundTruth t = walkJumpWalk();
    EXPECT_DOUBLE_EQ(adjustedRandIndex({101, 201}, {4, 2, 4}, t), 1.0);
    // Per-segment labels split the walks: agreement, but not full.
    const double split = adjustedRandIndex({101, 201}, {0, 1, 2}, t);
    EXPECT_GT(split, 0.3);
    EXPECT_LT(split, 0.9);
    // One label for everything knows nothing: 0.
    EXPECT_NEAR(adjustedRandIndex({}, {0}, t), 0.0, 1e-12);
}

TEST(AdjustedRandIndex, MatchesAHandComputedTable)
{
    // Reported thirds of 100 frames against truth halves a = 1-150, b = 151-300: the
    // contingency table is [[100, 0], [50, 50], [0, 100]].
    GroundTruth t;
    t.frameCount = 300;
    t.segments = {{1, 150, "a"}, {151, 300, "b"}};
    t.cuts = {{151, 151, 151}};
    auto c2 = [](double x) { return x * (x - 1) / 2; };
    const double index = c2(100) + c2(50) + c2(50) + c2(100);
    const double rows = 3 * c2(100), cols = 2 * c2(150);
    const double expected = rows * cols / c2(300);
    const double ari = (index - expected) / (0.5 * (rows + cols) - expected);
    EXPECT_NEAR(adjustedRandIndex({101, 201}, {0, 1, 2}, t), ari, 1e-12);
    EXPECT_THROW(adjustedRandIndex({101}, {0}, t), std::invalid_argument);
    // The same table given directly.
    Eigen::MatrixXd table(3, 2);
    table << 100, 0, 50, 50, 0, 100;
    EXPECT_NEAR(adjustedRandIndex(table), ari, 1e-12);
    EXPECT_TRUE(std::isnan(adjustedRandIndex(Eigen::MatrixXd::Zero(2, 2))));
}

TEST(AdjustedRandIndex, SummedTablesScoreSeveralClipsAsOne)
{
    // Two clips labelled by one library: walk-jump-walk, then jump-walk. Summing their tables
    // (labels and classes numbered alike) scores the library; one label per behaviour is 1.
    const GroundTruth first = walkJumpWalk();
    GroundTruth second;
    second.frameCount = 200;
    second.segments = {{1, 100, "jump"}, {101, 200, "walk"}};
    second.cuts = {{101, 101, 101}};
    // Classes of `second` in order of first appearance are jump, walk: swap to walk, jump.
    Eigen::MatrixXd b = labelContingency({101}, {1, 0}, second);
    b.col(0).swap(b.col(1));
    EXPECT_DOUBLE_EQ(adjustedRandIndex(labelContingency({101, 201}, {0, 1, 0}, first) + b), 1.0);
    // The second clip's walk labelled as the jump: below 1.
    Eigen::MatrixXd wrong = labelContingency({101}, {1, 1}, second);
    wrong.col(0).swap(wrong.col(1));
    EXPECT_LT(adjustedRandIndex(labelContingency({101, 201}, {0, 1, 0}, first) + wrong), 0.9);
}

} // namespace
} // namespace motioncuts
