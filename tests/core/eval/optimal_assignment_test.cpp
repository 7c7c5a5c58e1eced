// SPDX-License-Identifier: MIT
#include "core/eval/optimal_assignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <numeric>
#include <random>

namespace motioncuts {
namespace {

double assignedWeight(const Eigen::MatrixXd& w, const std::vector<int>& a)
{
    double total = 0.0;
    for (std::size_t i = 0; i < a.size(); ++i)
        if (a[i] >= 0)
            total += w(Eigen::Index(i), a[i]);
    return total;
}

// Best total over all injective partial maps, by permuting the larger side.
double bruteForce(const Eigen::MatrixXd& w)
{
    const int n = int(std::max(w.rows(), w.cols()));
    std::vector<int> perm(static_cast<std::size_t>(n));
    std::iota(perm.begin(), perm.end(), 0);
    double best = 0.0;
    do {
        double total = 0.0;
        for (int i = 0; i < w.rows(); ++i)
            if (perm[std::size_t(i)] < w.cols())
                total += std::max(0.0, w(i, perm[std::size_t(i)]));
        best = std::max(best, total);
    } while (std::next_permutation(perm.begin(), perm.end()));
    return best;
}

TEST(OptimalAssignment, MatchesBruteForceOnRandomRectangularMatrices)
{
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1.0, 5.0);
    for (int trial = 0; trial < 60; ++trial) {
        const int rows = 1 + int(rng() % 6), cols = 1 + int(rng() % 6);
        Eigen::MatrixXd w(rows, cols);
        for (int i = 0; i < rows; ++i)
            for (int j = 0; j < cols; ++j)
                w(i, j) = u(rng) < 1.0 ? 0.0 : u(rng);
        const std::vector<int> a = maximumWeightAssignment(w);
        ASSERT_EQ(a.size(), std::size_t(rows));
        std::vector<int> used;
        for (int i = 0; i < rows; ++i)
            if (const int j = a[std::size_t(i)]; j >= 0) {
                EXPECT_GT(w(i, j), 0.0);
                used.push_back(j);
            }
        std::sort(used.begin(), used.end());
        EXPECT_EQ(std::adjacent_find(used.begin(), used.end()), used.end()) << "column used twice";
        EXPECT_NEAR(assignedWeight(w, a), bruteForce(w), 1e-9) << trial;
    }
}

TEST(OptimalAssignment, EmptyMatrices)
{
    EXPECT_TRUE(maximumWeightAssignment(Eigen::MatrixXd(0, 3)).empty());
    EXPECT_EQ(maximumWeightAssignment(Eigen::MatrixXd(2, 0)), (std::vector<int>{-1, -1}));
}

} // namespace
} // namespace motioncuts
