// SPDX-License-Identifier: MIT
#include "ui/views/msg_heatmap.h"

#include "core/graph/banded_matrix.h"
#include "mouse_helpers.h"
#include "ui/views/segment_palette.h"
#include "ui/workers/background_pool.h"

#include <QSignalSpy>
#include <QTest>
#include <QThreadPool>

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <thread>

using motioncuts::BandedMatrix;
using motioncuts::MsgHeatmap;
namespace t = motioncuts::test;

namespace {
struct HeatmapFixture : ::testing::Test {
    MsgHeatmap view;
    std::shared_ptr<BandedMatrix> w;
    std::vector<int> frames;
    void SetUp() override
    {
        const int n = 400, band = 120;
        w = std::make_shared<BandedMatrix>(n, band);
        for (int i = 0; i < n; ++i)
            for (int o = 0; o <= band && i + o < n; ++o) w->upperRow(i)[o] = float(std::exp(-o / 50.0) * (1.0 + i * 1e-4));
        for (int k = 0; k < n; ++k) frames.push_back(700 + 4 * k); // every 4th source frame, from 700
        view.resize(600, 520);
        view.setGraph(w, frames);
    }
    /// Widget point inside cell (row, column), from the drawn square only.
    QPointF cellPoint(int row, int column) const
    {
        const QRectF r = view.imageRect();
        return {r.left() + (column + 0.5) / 400.0 * r.width(), r.top() + (row + 0.5) / 400.0 * r.height()};
    }
};
} // namespace

TEST_F(HeatmapFixture, HoverReportsFramesAndExactValue)
{
    QSignalSpy hovered(&view, &MsgHeatmap::hovered);
    t::move(&view, cellPoint(100, 150), Qt::NoButton);
    ASSERT_EQ(hovered.count(), 1);
    EXPECT_EQ(hovered.at(0).at(0).toInt(), 700 + 4 * 100);
    EXPECT_EQ(hovered.at(0).at(1).toInt(), 700 + 4 * 150);
    EXPECT_DOUBLE_EQ(hovered.at(0).at(2).toDouble(), double((*w)(100, 150)));
    t::move(&view, cellPoint(390, 10), Qt::NoButton); // outside the band: W = 0
    ASSERT_EQ(hovered.count(), 2);
    EXPECT_EQ(hovered.at(1).at(0).toInt(), 700 + 4 * 390);
    EXPECT_DOUBLE_EQ(hovered.at(1).at(2).toDouble(), 0.0);
    QSignalSpy ended(&view, &MsgHeatmap::hoverEnded);
    t::move(&view, QPointF(2, 2), Qt::NoButton);
    EXPECT_EQ(ended.count(), 1);
}

TEST_F(HeatmapFixture, ClickSeeksToTheColumnFrame)
{
    QSignalSpy seek(&view, &MsgHeatmap::seekRequested);
    t::press(&view, cellPoint(20, 333));
    ASSERT_EQ(seek.count(), 1);
    EXPECT_EQ(seek.at(0).at(0).toInt(), 700 + 4 * 333);
}

TEST_F(HeatmapFixture, ImageIsSquareAndPaintsDataAndSegmentOutlines)
{
    const QRectF r = view.imageRect();
    EXPECT_DOUBLE_EQ(r.width(), r.height());
    motioncuts::SegmentOverlay o;
    o.firstFrame = 700;
    o.lastFrame = 700 + 4 * 399;
    o.cuts = {700 + 4 * 200};
    o.labels = {4, 1};
    view.setOverlay(o);
    QImage image(view.size(), QImage::Format_RGB32);
    view.render(&image);
    // On the diagonal W is at its max: the top of viridis (allow smoothing).
    const QColor diag = image.pixelColor(cellPoint(50, 50).toPoint());
    EXPECT_GT(diag.red(), 200);
    EXPECT_GT(diag.green(), 190);
    // Far off the diagonal, outside the band: the dark end.
    const QColor off = image.pixelColor(cellPoint(380, 20).toPoint());
    EXPECT_LT(off.green(), 40);
    // The second segment's block corner is outlined in label 1's colour.
    const QRgb outline = motioncuts::SegmentPalette::colour(1).rgb();
    const QPoint corner = QPointF(r.left() + 200.0 / 400.0 * r.width(), r.bottom() - 30).toPoint();
    bool found = false;
    for (int dx = -2; dx <= 2 && !found; ++dx) found = (image.pixel(corner + QPoint(dx, 0)) & 0xFFFFFF) == (outline & 0xFFFFFF);
    EXPECT_TRUE(found);
}

TEST_F(HeatmapFixture, LogScaleRebuildsTheImage)
{
    const QImage before = view.heatmap().image();
    view.setLogScale(true);
    EXPECT_TRUE(view.logScale());
    EXPECT_EQ(view.heatmap().colourMap().scale(), motioncuts::ColourMap::Scale::Log);
    EXPECT_NE(view.heatmap().image(), before);
    EXPECT_THROW(view.setGraph(w, {1, 2, 3}), std::invalid_argument);
}

TEST(MsgHeatmapLongGraph, IsDrawnOffTheGuiThreadAndTheNewestGraphWins)
{
    // Above kSynchronousEntries the image is built on the pool: setGraph returns at once, the
    // view says it is drawing, and the image that arrives is the one a direct build gives.
    auto graph = [](int n, int band, float scale) {
        auto w = std::make_shared<BandedMatrix>(n, band);
        for (int i = 0; i < n; ++i)
            for (int o = 0; o <= band && i + o < n; ++o) w->upperRow(i)[o] = scale * float(std::exp(-o / 300.0));
        return w;
    };
    const int n = 3000, band = 1500;
    ASSERT_GT(std::size_t(n) * std::size_t(band + 1), MsgHeatmap::kSynchronousEntries);
    std::vector<int> frames(n);
    for (int k = 0; k < n; ++k) frames[std::size_t(k)] = k + 1;
    MsgHeatmap view;
    view.resize(600, 520);
    QSignalSpy ready(&view, &MsgHeatmap::heatmapReady);
    const auto first = graph(n, band, 0.5f), second = graph(n, band, 1.0f);
    view.setGraph(first, frames);
    EXPECT_TRUE(view.heatmap().isNull()); // not drawn yet; hover finds no cell meanwhile
    view.setGraph(second, frames);        // before the first build is in: it must not show
    ASSERT_TRUE(ready.wait(10000));
    QTest::qWait(200); // the first build's late result, if it were installed, would be in by now
    EXPECT_EQ(ready.count(), 1);
    motioncuts::HeatmapImage::Options options;
    options.reduction = motioncuts::HeatmapImage::Reduction::Max;
    const motioncuts::HeatmapImage expected = motioncuts::HeatmapImage::build(*second, options);
    ASSERT_FALSE(view.heatmap().isNull());
    EXPECT_EQ(view.heatmap().image(), expected.image());
    EXPECT_FLOAT_EQ(view.heatmap().reducedValue(0, 0), 1.0f);
    // A short graph after a long one is drawn at once.
    auto small = graph(100, 20, 1.0f);
    view.setGraph(small, std::vector<int>(frames.begin(), frames.begin() + 100));
    EXPECT_EQ(view.heatmap().frameCount(), 100);
}

TEST(MsgHeatmapLongGraph, TheGraphItReplacesIsFreedOffTheGuiThread)
{
    // Freeing an hour's W (~600 MB) unmaps it page by page: tens of ms the GUI must not wait.
    std::atomic<int> freed{0};
    std::thread::id freedOn;
    std::shared_ptr<const BandedMatrix> old(new BandedMatrix(200, 20), [&](const BandedMatrix* w) {
        freedOn = std::this_thread::get_id();
        delete w;
        ++freed;
    });
    std::vector<int> frames(200);
    for (int k = 0; k < 200; ++k) frames[std::size_t(k)] = k + 1;
    MsgHeatmap view;
    view.setGraph(old, frames);
    old.reset(); // the view is the only owner now
    ASSERT_EQ(freed, 0);
    view.setGraph(std::make_shared<BandedMatrix>(200, 20), frames);
    motioncuts::backgroundPool()->waitForDone();
    ASSERT_EQ(freed, 1);
    EXPECT_NE(freedOn, std::this_thread::get_id());
}
