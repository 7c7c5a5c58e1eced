// SPDX-License-Identifier: MIT
#include "ui/views/colour_map.h"
#include "ui/views/segment_palette.h"

#include <QColor>

#include <gtest/gtest.h>

#include <cmath>
#include <set>
#include <stdexcept>

using motioncuts::ColourMap;

namespace {
double luminance(QRgb c)
{
    // Relative luminance of linearised sRGB.
    auto lin = [](int v) {
        const double s = v / 255.0;
        return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
    };
    return 0.2126 * lin(qRed(c)) + 0.7152 * lin(qGreen(c)) + 0.0722 * lin(qBlue(c));
}
} // namespace

TEST(ColourMap, ViridisEndpointsAreDarkPurpleAndYellow)
{
    EXPECT_EQ(ColourMap::viridis(0.0) & 0xFFFFFF, 0x440154u);
    EXPECT_EQ(ColourMap::viridis(1.0) & 0xFFFFFF, 0xFDE725u);
    EXPECT_EQ(ColourMap::viridis(-3.0), ColourMap::viridis(0.0));
    EXPECT_EQ(ColourMap::viridis(7.0), ColourMap::viridis(1.0));
    EXPECT_EQ(qAlpha(ColourMap::viridis(0.5)), 255);
}

TEST(ColourMap, LuminanceIncreasesMonotonically)
{
    // Step by step, allow only 8-bit rounding noise (well under one grey level, ~0.0008 near
    // the middle); over 16 steps the rise must be strict.
    double previous = -1.0;
    for (int k = 0; k <= 255; ++k) {
        const double l = luminance(ColourMap::viridis(k / 255.0));
        EXPECT_GE(l, previous - 5e-4) << "at step " << k;
        previous = l;
    }
    for (int k = 16; k <= 255; k += 16)
        EXPECT_GT(luminance(ColourMap::viridis(k / 255.0)), luminance(ColourMap::viridis((k - 16) / 255.0))) << k;
    EXPECT_GT(luminance(ColourMap::viridis(1.0)), 10 * luminance(ColourMap::viridis(0.0)));
}

TEST(ColourMap, LinearScaleNormalises)
{
    const ColourMap map(2.0, 6.0);
    EXPECT_DOUBLE_EQ(map.normalise(2.0), 0.0);
    EXPECT_DOUBLE_EQ(map.normalise(4.0), 0.5);
    EXPECT_DOUBLE_EQ(map.normalise(6.0), 1.0);
    EXPECT_DOUBLE_EQ(map.normalise(100.0), 1.0);
    EXPECT_DOUBLE_EQ(map.valueAt(0.25), 3.0);
    EXPECT_EQ(map.map(6.0), ColourMap::viridis(1.0));
}

TEST(ColourMap, LogScaleSpreadsDecades)
{
    const ColourMap map(0.0, 1.0, ColourMap::Scale::Log, 4.0);
    EXPECT_DOUBLE_EQ(map.normalise(0.0), 0.0);
    EXPECT_DOUBLE_EQ(map.normalise(1e-6), 0.0);
    EXPECT_NEAR(map.normalise(1e-2), 0.5, 1e-12);
    EXPECT_NEAR(map.normalise(1e-3), 0.25, 1e-12);
    EXPECT_NEAR(map.normalise(1.0), 1.0, 1e-12);
    EXPECT_NEAR(map.valueAt(0.75), 1e-1, 1e-12);
    // A small value is much brighter on the log scale than on the linear one.
    const ColourMap linear(0.0, 1.0);
    EXPECT_GT(map.normalise(0.01), linear.normalise(0.01) + 0.4);
}

TEST(ColourMap, RejectsBadRanges)
{
    EXPECT_THROW(ColourMap(1.0, 0.0), std::invalid_argument);
    EXPECT_THROW(ColourMap(0.0, 1.0, ColourMap::Scale::Log, 0.0), std::invalid_argument);
}

TEST(SegmentPalette, BaseColoursAreDistinctAndLaterLabelsStillDiffer)
{
    std::set<QRgb> seen;
    for (int k = 0; k < 3 * motioncuts::SegmentPalette::baseCount(); ++k)
        seen.insert(motioncuts::SegmentPalette::colour(k).rgb());
    EXPECT_EQ(int(seen.size()), 3 * motioncuts::SegmentPalette::baseCount());
    EXPECT_EQ(motioncuts::SegmentPalette::colour(0).rgb() & 0xFFFFFF, 0xE69F00u); // Okabe-Ito orange
}
