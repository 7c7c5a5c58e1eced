// SPDX-License-Identifier: MIT
#include "core/segment/behaviour_labels.h"

#include "tests/support/planted_sequence.h"

#include <gtest/gtest.h>

#include <stdexcept>

namespace motioncuts {
namespace {

TEST(BehaviourLabels, RecurringPatternsShareALabel)
{
    // Patterns 0 1 0 2 1: five segments, three behaviours.
    const Eigen::MatrixXd x = test::plantedSequence({120, 90, 150, 100, 80}, {0, 1, 0, 2, 1}, 0.1);
    const std::vector<int> cuts = {120, 210, 360, 460};
    EXPECT_EQ(behaviourLabels(x, cuts), (std::vector<int>{0, 1, 0, 2, 1}));
    // A segment split in two by an extra cut is still one behaviour.
    EXPECT_EQ(behaviourLabels(x, {60, 120, 210, 360, 460}), (std::vector<int>{0, 0, 1, 0, 2, 1}));
}

TEST(BehaviourLabels, TheCountCanBeForced)
{
    const Eigen::MatrixXd x = test::plantedSequence({120, 90, 150, 100, 80}, {0, 1, 0, 2, 1}, 0.1);
    const std::vector<int> cuts = {120, 210, 360, 460};
    BehaviourLabelParams p;
    p.behaviours = 5;
    EXPECT_EQ(behaviourLabels(x, cuts, p), (std::vector<int>{0, 1, 2, 3, 4}));
    p.behaviours = 1;
    EXPECT_EQ(behaviourLabels(x, cuts, p), (std::vector<int>{0, 0, 0, 0, 0}));
    p.behaviours = 3;
    EXPECT_EQ(behaviourLabels(x, cuts, p), (std::vector<int>{0, 1, 0, 2, 1}));
}

TEST(BehaviourLabels, OneSegmentAndBadInput)
{
    const Eigen::MatrixXd x = test::plantedSequence({50, 50}, {0, 1}, 0.1);
    EXPECT_EQ(behaviourLabels(x, {}), (std::vector<int>{0}));
    EXPECT_THROW(behaviourLabels(x, {0}), std::invalid_argument);
    EXPECT_THROW(behaviourLabels(x, {60, 40}), std::invalid_argument);
    EXPECT_THROW(behaviourLabels(x, {100}), std::invalid_argument);
    BehaviourLabelParams p;
    p.behaviours = -1;
    EXPECT_THROW(behaviourLabels(x, {50}, p), std::invalid_argument);
}

TEST(GroupSegments, SegmentsOfTwoMatricesGroupAsTheirConcatenationDoes)
{
    // Two "clips" of one layout; stacked, they are one clip with a cut at the junction.
    const Eigen::MatrixXd x = test::plantedSequence({120, 90, 150, 100, 80}, {0, 1, 0, 2, 1}, 0.1);
    const Eigen::MatrixXd a = x.topRows(210), b = x.bottomRows(x.rows() - 210);
    const std::vector<int> labels = groupSegments({{&a, 0, 120}, {&a, 120, 210}, {&b, 0, 150}, {&b, 150, 250}, {&b, 250, 330}});
    EXPECT_EQ(labels, behaviourLabels(x, {120, 210, 360, 460}));
    EXPECT_EQ(labels, (std::vector<int>{0, 1, 0, 2, 1}));
}

TEST(GroupSegments, RefusesRowsOutsideTheirMatrixAndMixedWidths)
{
    const Eigen::MatrixXd a = test::plantedSequence({50, 50}, {0, 1}, 0.1);
    const Eigen::MatrixXd narrow = a.leftCols(a.cols() - 1);
    EXPECT_TRUE(groupSegments({}).empty());
    EXPECT_EQ(groupSegments({{&a, 0, 100}}), (std::vector<int>{0}));
    EXPECT_THROW(groupSegments({{&a, 0, 101}, {&a, 0, 10}}), std::invalid_argument);
    EXPECT_THROW(groupSegments({{&a, 10, 10}, {&a, 0, 10}}), std::invalid_argument);
    EXPECT_THROW(groupSegments({{&a, 0, 50}, {&narrow, 0, 50}}), std::invalid_argument);
    EXPECT_THROW(groupSegments({{nullptr, 0, 50}}), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
