// SPDX-License-Identifier: MIT
// BandedMatrix storage: zero on construction even where the allocator reuses freed memory
// (and, filled band only, zero past the last column),
// 64-byte aligned (reproducible SIMD peeling), copies are deep.
#include "core/graph/banded_matrix.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <random>
#include <vector>
#include <stdexcept>

namespace motioncuts {
namespace {

TEST(BandedMatrix, StartsAtZeroEvenInReusedMemory)
{
    for (int round = 0; round < 4; ++round) {
        // Small (heap, reused after free) and large (mmap) blocks alike.
        for (const auto& [n, band] : {std::pair{100, 20}, std::pair{3000, 1200}}) {
            {
                BandedMatrix dirty(n, band);
                for (int i = 0; i < n; ++i)
                    for (int o = 0; o <= band; ++o)
                        dirty.upperRow(i)[o] = 7.5f;
            }
            const BandedMatrix fresh(n, band);
            double sum = 0.0;
            for (int i = 0; i < n; ++i)
                for (int o = 0; o <= band; ++o)
                    sum += fresh.upperRow(i)[o];
            EXPECT_EQ(sum, 0.0) << n << " x " << band << ", round " << round;
        }
    }
}

TEST(BandedMatrix, BandOnlyKeepsTheSlotsPastTheLastColumnZeroInReusedMemory)
{
    // BandOnly skips the zero fill of the band (its caller writes it), never that of the
    // slots past column N - 1, which readers rely on.
    for (int round = 0; round < 4; ++round) {
        for (const auto& [n, band] : {std::pair{100, 20}, std::pair{3000, 1200}, std::pair{50, 80}}) {
            {
                BandedMatrix dirty(n, band);
                for (int i = 0; i < n; ++i)
                    for (int o = 0; o <= dirty.bandwidth(); ++o)
                        dirty.upperRow(i)[o] = 7.5f;
            }
            const BandedMatrix fresh(n, band, BandedMatrix::Fill::BandOnly);
            int nonZeroPastTheEnd = 0;
            for (int i = 0; i < n; ++i)
                for (int o = n - i; o <= fresh.bandwidth(); ++o)
                    nonZeroPastTheEnd += fresh.upperRow(i)[o] != 0.0f;
            EXPECT_EQ(nonZeroPastTheEnd, 0) << n << " x " << band << ", round " << round;
            EXPECT_EQ(reinterpret_cast<std::uintptr_t>(fresh.upperRow(0)) % 64, 0u);
        }
    }
}

TEST(BandedMatrix, MultiplyGivesTheDenseProductForEveryShapeOfBand)
{
    // Two rows at a time with a one-row tail: odd and even sizes, empty, partial and full bands.
    std::mt19937 random(11);
    std::uniform_real_distribution<float> value(0.0f, 1.0f);
    for (int n : {1, 2, 3, 7, 64, 65, 200})
        for (int band : {0, 1, 2, 5, n - 1, n + 3}) {
            if (band < 0)
                continue;
            BandedMatrix m(n, band);
            for (int i = 0; i < n; ++i)
                for (int o = 0; o <= std::min(m.bandwidth(), n - 1 - i); ++o)
                    m.upperRow(i)[o] = value(random);
            std::vector<double> x(std::size_t(n), 0.0), y(std::size_t(n), -1.0);
            for (double& v : x)
                v = double(value(random)) - 0.5;
            m.multiply(x.data(), y.data());
            for (int i = 0; i < n; ++i) {
                double expected = 0.0;
                for (int j = 0; j < n; ++j)
                    expected += double(m(i, j)) * x[std::size_t(j)];
                EXPECT_NEAR(y[std::size_t(i)], expected, 1e-12 * n) << "n " << n << ", band " << band << ", row " << i;
            }
        }
}

TEST(BandedMatrix, RowsAreAlignedToTheWidestSimdPacket)
{
    for (int n : {1, 17, 1145}) {
        const BandedMatrix m(n, 64);
        EXPECT_EQ(reinterpret_cast<std::uintptr_t>(m.upperRow(0)) % 64, 0u) << n;
    }
}

TEST(BandedMatrix, CopiesAreDeepAndEntriesSymmetric)
{
    BandedMatrix a(5, 2);
    a.upperRow(1)[2] = 3.0f; // (1, 3)
    BandedMatrix b = a;
    b.upperRow(1)[2] = 4.0f;
    EXPECT_EQ(a(1, 3), 3.0f);
    EXPECT_EQ(a(3, 1), 3.0f);
    EXPECT_EQ(b(1, 3), 4.0f);
    EXPECT_EQ(a(0, 4), 0.0f) << "outside the band";
    EXPECT_EQ(a.bandwidth(), 2);
    EXPECT_EQ(BandedMatrix(3, 10).bandwidth(), 2) << "clipped to N - 1";
    EXPECT_THROW(BandedMatrix(-1, 2), std::invalid_argument);
}

} // namespace
} // namespace motioncuts
