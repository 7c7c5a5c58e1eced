// SPDX-License-Identifier: MIT
// CutWindowNcut: the Ncut on W of any cuts inside fixed windows, from the rows those cuts can
// touch: the same bits as contiguousNcutValue on the whole W.
#include "core/segment/cut_window_ncut.h"

#include "core/segment/ncut_value.h"
#include "random_graphs.h"

#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

namespace motioncuts {
namespace {

TEST(CutWindowNcut, EveryCutChoiceInTheWindowsGivesContiguousNcutValuesBits)
{
    // Windows far apart (rows between them kept only as sums), close together (overlapping
    // bands) and at the clip's ends, on a band narrower and one wider than the gaps.
    for (const int band : {12, 70}) {
        const BandedMatrix W = test::randomBandedGraph(400, band, 17, 0.02);
        const std::vector<std::pair<int, int>> windows = {{1, 6}, {40, 52}, {60, 75}, {250, 262}, {390, 399}};
        const CutWindowNcut ncut(W, windows);
        std::mt19937 rng(5);
        int compared = 0;
        for (int trial = 0; trial < 400; ++trial) {
            std::vector<int> cuts;
            for (const auto& [first, last] : windows)
                cuts.push_back(std::uniform_int_distribution<int>(first, last)(rng));
            SCOPED_TRACE(::testing::Message() << "band " << band << ", trial " << trial);
            EXPECT_EQ(ncut(cuts), contiguousNcutValue(W, cuts)); // bits, not nearness
            ++compared;
        }
        EXPECT_EQ(compared, 400);
        if (band == 12) {
            EXPECT_LT(ncut.memoryBytes(), W.memoryBytes()) << "rows far from every window are kept as two sums";
        }
    }
}

TEST(CutWindowNcut, RefusesCutsOutsideTheirWindows)
{
    const BandedMatrix W = test::randomBandedGraph(100, 10, 3);
    const CutWindowNcut ncut(W, {{10, 20}, {50, 60}});
    EXPECT_NO_THROW(ncut({10, 60}));
    EXPECT_THROW(ncut({9, 55}), std::invalid_argument);
    EXPECT_THROW(ncut({15, 61}), std::invalid_argument);
    EXPECT_THROW(ncut({15}), std::invalid_argument);
    EXPECT_THROW(CutWindowNcut(W, {{0, 5}}), std::invalid_argument);
    EXPECT_THROW(CutWindowNcut(W, {{90, 100}}), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
