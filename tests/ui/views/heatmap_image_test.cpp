// SPDX-License-Identifier: MIT
#include "ui/views/heatmap_image.h"

#include "core/graph/banded_matrix.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <stdexcept>

using motioncuts::BandedMatrix;
using motioncuts::ColourMap;
using motioncuts::HeatmapImage;

namespace {
/// Three behaviours of 100 frames: W = 1 inside a block, 0.05 across blocks, within the band.
BandedMatrix blockMatrix(int n = 300, int band = 60)
{
    BandedMatrix w(n, band);
    for (int i = 0; i < n; ++i)
        for (int o = 0; o <= band && i + o < n; ++o) w.upperRow(i)[o] = (i / 100 == (i + o) / 100) ? 1.0f : 0.05f;
    return w;
}
} // namespace

TEST(HeatmapImage, BlockStructureGivesBrightDiagonalBlocks)
{
    HeatmapImage::Options options;
    options.maxPixels = 100;
    const HeatmapImage h = HeatmapImage::build(blockMatrix(), options);
    ASSERT_EQ(h.pixels(), 100);
    ASSERT_EQ(h.blockSize(), 3);
    const QImage& img = h.image();
    ASSERT_EQ(img.size(), QSize(100, 100));
    const QRgb bright = ColourMap::viridis(1.0);
    const QRgb dark = ColourMap::viridis(0.0);
    // Inside each diagonal block (pixel 10 = frames 30..32, etc.).
    EXPECT_EQ(img.pixel(10, 10), bright);
    EXPECT_EQ(img.pixel(50, 45), bright);
    EXPECT_EQ(img.pixel(80, 90), bright);
    // Across blocks but within the band: the dim 0.05 value.
    EXPECT_FLOAT_EQ(h.reducedValue(30, 36), 0.05f);
    EXPECT_EQ(img.pixel(36, 30), ColourMap::viridis(0.05));
    // Outside the band: zero.
    EXPECT_EQ(img.pixel(40, 10), dark);
    EXPECT_EQ(img.pixel(10, 40), dark);
    EXPECT_FLOAT_EQ(h.reducedValue(90, 5), 0.0f);
}

TEST(HeatmapImage, LogScaleLiftsSmallValues)
{
    HeatmapImage::Options options;
    options.maxPixels = 100;
    const HeatmapImage linear = HeatmapImage::build(blockMatrix(), options);
    options.scale = ColourMap::Scale::Log;
    const HeatmapImage log = HeatmapImage::build(blockMatrix(), options);
    EXPECT_EQ(log.colourMap().scale(), ColourMap::Scale::Log);
    // 0.05 over 4 decades: log(0.05 / 1e-4) / log(1e4) ~ 0.67.
    EXPECT_EQ(log.image().pixel(36, 30), ColourMap::viridis(std::log10(0.05 / 1e-4) / 4.0));
    EXPECT_NE(log.image().pixel(36, 30), linear.image().pixel(36, 30));
    EXPECT_EQ(log.image().pixel(10, 10), linear.image().pixel(10, 10)); // max maps to the top either way
    EXPECT_EQ(log.image().pixel(40, 10), ColourMap::viridis(0.0));      // zero stays dark
}

TEST(HeatmapImage, DownsamplesToAtMostMaxPixels)
{
    struct Case { int n, maxPixels, expectedBlock, expectedSide; };
    for (const Case c : {Case{5000, 1024, 5, 1000}, Case{1000, 1024, 1, 1000}, Case{1025, 1024, 2, 513},
                         Case{7, 3, 3, 3}}) {
        HeatmapImage::Options options;
        options.maxPixels = c.maxPixels;
        const HeatmapImage h = HeatmapImage::build(BandedMatrix(c.n, 2), options);
        EXPECT_EQ(h.blockSize(), c.expectedBlock) << c.n;
        EXPECT_EQ(h.pixels(), c.expectedSide) << c.n;
        EXPECT_EQ(h.image().width(), c.expectedSide);
        EXPECT_LE(h.pixels(), c.maxPixels);
        EXPECT_EQ(h.frameCount(), c.n);
    }
    HeatmapImage::Options bad;
    bad.maxPixels = 0;
    EXPECT_THROW(HeatmapImage::build(BandedMatrix(4, 1), bad), std::invalid_argument);
    EXPECT_TRUE(HeatmapImage::build(BandedMatrix()).isNull());
}

TEST(HeatmapImage, MaxReductionMatchesBruteForce)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    const int n = 157, band = 23;
    BandedMatrix w(n, band);
    for (int i = 0; i < n; ++i)
        for (int o = 0; o <= band && i + o < n; ++o) w.upperRow(i)[o] = uniform(rng);
    HeatmapImage::Options options;
    options.maxPixels = 40;
    const HeatmapImage h = HeatmapImage::build(w, options);
    const int b = h.blockSize();
    for (int p = 0; p < h.pixels(); ++p)
        for (int q = 0; q < h.pixels(); ++q) {
            float expected = 0.0f;
            for (int i = p * b; i < std::min(n, (p + 1) * b); ++i)
                for (int j = q * b; j < std::min(n, (q + 1) * b); ++j) expected = std::max(expected, w(i, j));
            ASSERT_FLOAT_EQ(h.reducedValue(p, q), expected) << p << "," << q;
        }
}

TEST(HeatmapImage, MeanReductionCountsZerosOutsideTheBand)
{
    BandedMatrix w(4, 1);
    for (int i = 0; i < 4; ++i)
        for (int o = 0; o <= 1 && i + o < 4; ++o) w.upperRow(i)[o] = 1.0f;
    HeatmapImage::Options options;
    options.maxPixels = 2;
    options.reduction = HeatmapImage::Reduction::Mean;
    const HeatmapImage h = HeatmapImage::build(w, options);
    EXPECT_FLOAT_EQ(h.reducedValue(0, 0), 1.0f);  // (0,0) (0,1) (1,0) (1,1) all in the band
    EXPECT_FLOAT_EQ(h.reducedValue(0, 1), 0.25f); // only (1,2)
    EXPECT_FLOAT_EQ(h.reducedValue(1, 0), 0.25f); // its mirror (2,1)
    EXPECT_FLOAT_EQ(h.reducedValue(1, 1), 1.0f);
}
