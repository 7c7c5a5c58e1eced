// SPDX-License-Identifier: MIT
#include "core/eval/sample_summary.h"

#include <gtest/gtest.h>

#include <cmath>

namespace motioncuts {
namespace {

TEST(SampleSummary, MeanAndStudentInterval)
{
    // Mean 3, sample SD sqrt(2.5); t(0.975, 4) = 2.776.
    const SampleSummary s = SampleSummary::of({1, 2, 3, 4, 5});
    EXPECT_EQ(s.n, 5u);
    EXPECT_DOUBLE_EQ(s.mean, 3.0);
    EXPECT_NEAR(s.halfWidth95, 2.776 * std::sqrt(2.5) / std::sqrt(5.0), 1e-9);
    // Large samples approach the normal 1.96.
    std::vector<double> many;
    for (int i = 0; i < 1000; ++i)
        many.push_back(i % 2);
    const SampleSummary m = SampleSummary::of(many);
    EXPECT_NEAR(m.halfWidth95 / (std::sqrt(0.25 * 1000 / 999.0) / std::sqrt(1000.0)), 1.962, 2e-3);
}

TEST(SampleSummary, NaNsAreLeftOutAndTinySamplesHaveNoInterval)
{
    const SampleSummary s = SampleSummary::of({2.0, NAN, 4.0});
    EXPECT_EQ(s.n, 2u);
    EXPECT_DOUBLE_EQ(s.mean, 3.0);
    EXPECT_NEAR(s.halfWidth95, 12.706 * std::sqrt(2.0) / std::sqrt(2.0), 1e-9);
    EXPECT_TRUE(std::isnan(SampleSummary::of({1.0}).halfWidth95));
    EXPECT_TRUE(std::isnan(SampleSummary::of({}).mean));
}

} // namespace
} // namespace motioncuts
