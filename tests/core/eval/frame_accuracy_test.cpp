// SPDX-License-Identifier: MIT
#include "core/eval/frame_accuracy.h"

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
