// SPDX-License-Identifier: MIT
#include "ui/views/similarity_plot.h"

#include "mouse_helpers.h"
#include "ui/views/segment_palette.h"

#include <QImage>
#include <QSignalSpy>
#include <QWheelEvent>

#include <gtest/gtest.h>

#include <cmath>

using motioncuts::SegmentOverlay;
using motioncuts::SimilarityPlot;
namespace t = motioncuts::test;

namespace {
/// Source frames 101..1100; the curve at every 4th frame (a 30 fps working rate).
struct PlotFixture : ::testing::Test {
    SimilarityPlot plot;
    void SetUp() override
    {
        plot.resize(800, 240);
        std::vector<float> values;
        std::vector<int> frames;
        for (int f = 101; f <= 1100; f += 4) {
            frames.push_back(f);
            values.push_back(0.8f + 0.2f * float(std::sin(f * 0.01)));
        }
        plot.setCurve(values, frames);
        SegmentOverlay o;
        o.firstFrame = 101;
        o.lastFrame = 1100;
        o.cuts = {400, 700};
        o.labels = {0, 1, 2};
        o.groundTruthCuts = {410};
        o.cutMatched = {true, false};
        plot.setOverlay(o);
    }
    /// x of the continuous frame coordinate `f` computed from the plot area only.
    double xOf(double f) const
    {
        const QRectF r = plot.plotRect();
        return r.left() + (f - 100.5) / 1000.0 * r.width();
    }
};
} // namespace

TEST_F(PlotFixture, ClickOnEmptyAreaSeeksToTheFrameUnderTheMouse)
{
    QSignalSpy seek(&plot, &SimilarityPlot::seekRequested);
    const QRectF r = plot.plotRect();
    const double x = xOf(251.8); // nearest frame 252
    t::press(&plot, QPointF(x, r.center().y()));
    t::release(&plot, QPointF(x, r.center().y()));
    ASSERT_EQ(seek.count(), 1);
    EXPECT_EQ(seek.at(0).at(0).toInt(), 252);
    // Dragging scrubs.
    t::press(&plot, QPointF(xOf(500.2), r.center().y()));
    t::move(&plot, QPointF(xOf(600.1), r.center().y()));
    t::release(&plot, QPointF(xOf(600.1), r.center().y()));
    EXPECT_EQ(seek.last().at(0).toInt(), 600);
}

TEST_F(PlotFixture, DraggingACutHandleEmitsOneFinishedWithOldAndNewFrames)
{
    QSignalSpy started(&plot, &SimilarityPlot::cutDragStarted);
    QSignalSpy moved(&plot, &SimilarityPlot::cutDragMoved);
    QSignalSpy finished(&plot, &SimilarityPlot::cutDragFinished);
    QSignalSpy seek(&plot, &SimilarityPlot::seekRequested);
    const QPointF handle = plot.cutHandleCentre(0);
    EXPECT_NEAR(handle.x(), xOf(399.5), 0.01); // the line sits before the segment's first frame
    t::press(&plot, handle);
    t::move(&plot, QPointF(xOf(420.0), handle.y()));
    t::move(&plot, QPointF(xOf(449.6), handle.y())); // boundary 449.6 -> first frame 450
    t::release(&plot, QPointF(xOf(449.6), handle.y()));
    ASSERT_EQ(started.count(), 1);
    EXPECT_EQ(started.at(0).at(0).toInt(), 0);
    ASSERT_GE(moved.count(), 2);
    EXPECT_EQ(moved.last().at(1).toInt(), 450);
    ASSERT_EQ(finished.count(), 1);
    EXPECT_EQ(finished.at(0).at(0).toInt(), 0);
    EXPECT_EQ(finished.at(0).at(1).toInt(), 400);
    EXPECT_EQ(finished.at(0).at(2).toInt(), 450);
    EXPECT_EQ(seek.count(), 0);
    EXPECT_EQ(plot.overlay().cuts[0], 450);
}

TEST_F(PlotFixture, CutDragIsClampedBetweenNeighbours)
{
    QSignalSpy finished(&plot, &SimilarityPlot::cutDragFinished);
    QPointF handle = plot.cutHandleCentre(0);
    t::press(&plot, handle);
    t::move(&plot, QPointF(xOf(900), handle.y())); // past cut 1 at 700
    t::release(&plot, QPointF(xOf(900), handle.y()));
    ASSERT_EQ(finished.count(), 1);
    EXPECT_EQ(finished.at(0).at(2).toInt(), 699);

    handle = plot.cutHandleCentre(1);
    t::press(&plot, handle);
    t::move(&plot, QPointF(plot.width() - 1.0, handle.y())); // past the clip end
    t::release(&plot, QPointF(plot.width() - 1.0, handle.y()));
    ASSERT_EQ(finished.count(), 2);
    EXPECT_EQ(finished.at(1).at(1).toInt(), 700);
    EXPECT_EQ(finished.at(1).at(2).toInt(), 1100);

    handle = plot.cutHandleCentre(0);
    t::press(&plot, handle);
    t::move(&plot, QPointF(1.0, handle.y())); // before the clip start
    t::release(&plot, QPointF(1.0, handle.y()));
    ASSERT_EQ(finished.count(), 3);
    EXPECT_EQ(finished.at(2).at(2).toInt(), 102); // first segment keeps at least frame 101
}

TEST_F(PlotFixture, ClickOnHandleWithoutMovingIsACutClick)
{
    QSignalSpy clicked(&plot, &SimilarityPlot::cutClicked);
    QSignalSpy finished(&plot, &SimilarityPlot::cutDragFinished);
    QSignalSpy started(&plot, &SimilarityPlot::cutDragStarted);
    const QPointF handle = plot.cutHandleCentre(1);
    t::press(&plot, handle);
    t::release(&plot, handle);
    ASSERT_EQ(clicked.count(), 1);
    EXPECT_EQ(clicked.at(0).at(0).toInt(), 1);
    EXPECT_EQ(finished.count(), 0);
    EXPECT_EQ(started.count(), 0);
}

TEST_F(PlotFixture, WheelZoomsAroundTheMouseAndDoubleClickResets)
{
    const double anchor = 300.0;
    const QPointF pos(xOf(anchor), plot.plotRect().center().y());
    QWheelEvent wheel(pos, plot.mapToGlobal(pos), QPoint(), QPoint(0, 240), Qt::NoButton, Qt::NoModifier,
                      Qt::NoScrollPhase, false);
    QApplication::sendEvent(&plot, &wheel);
    const double span = plot.viewEnd() - plot.viewStart();
    EXPECT_NEAR(span, 1000.0 / (1.25 * 1.25), 1e-6);
    // The frame under the mouse stays under the mouse.
    EXPECT_NEAR(plot.xForFrame(anchor), pos.x(), 1e-6);
    t::sendMouse(&plot, QEvent::MouseButtonDblClick, pos, Qt::LeftButton, Qt::LeftButton);
    EXPECT_DOUBLE_EQ(plot.viewStart(), 100.5);
    EXPECT_DOUBLE_EQ(plot.viewEnd(), 1100.5);
}

TEST_F(PlotFixture, HoverOverAHandleChangesTheCursor)
{
    t::move(&plot, plot.cutHandleCentre(0), Qt::NoButton);
    EXPECT_EQ(plot.cursor().shape(), Qt::SizeHorCursor);
    t::move(&plot, QPointF(xOf(250), plot.plotRect().center().y()), Qt::NoButton);
    EXPECT_EQ(plot.cursor().shape(), Qt::ArrowCursor);
}

TEST(SimilarityPlot, RejectsMismatchedCurve)
{
    SimilarityPlot plot;
    EXPECT_THROW(plot.setCurve({1.0f, 2.0f}, {1}), std::invalid_argument);
}

TEST(SimilarityPlot, ADenseCurveIsFilledInEachSegmentsColourBelowItsEnvelopeOnly)
{
    // 20,000 points on ~720 columns: the dense path (one column of area per pixel).
    SimilarityPlot plot;
    plot.resize(800, 240);
    std::vector<float> values(20000, 0.8f);
    std::vector<int> frames(values.size());
    for (std::size_t k = 0; k < frames.size(); ++k)
        frames[k] = int(k) + 1;
    values[10000] = 0.2f; // the value range reaches down to 0.2
    plot.setCurve(values, frames);
    SegmentOverlay o;
    o.firstFrame = 1;
    o.lastFrame = 20000;
    o.cuts = {10001};
    o.labels = {0, 1};
    o.selectedSegment = 1;
    plot.setOverlay(o);
    const QImage image = plot.grab().toImage().convertToFormat(QImage::Format_RGB32);
    const QRectF r = plot.plotRect();
    const double lo = 0.2 - 0.6 * 0.08, hi = 0.8 + 0.6 * 0.08; // the padded value range
    const double yEnvelope = r.bottom() - (0.8 - lo) / (hi - lo) * r.height();
    auto over = [](QColor top, QColor under) {
        const double a = top.alphaF();
        auto mix = [a](float t, float u) { return float(t * a + u * (1 - a)); };
        return QColor::fromRgbF(mix(top.redF(), under.redF()), mix(top.greenF(), under.greenF()),
                                mix(top.blueF(), under.blueF()));
    };
    auto expected = [&](int segment, bool underCurve) {
        QColor band = motioncuts::SegmentPalette::colour(segment);
        band.setAlpha(segment == 1 ? 90 : 38);
        QColor c = over(band, plot.palette().color(QPalette::Base));
        if (underCurve) {
            QColor area = motioncuts::SegmentPalette::colour(segment);
            area.setAlpha(segment == 1 ? 230 : 170);
            c = over(area, c);
        }
        return c;
    };
    auto near = [](QColor a, QColor b) {
        return std::abs(a.red() - b.red()) <= 3 && std::abs(a.green() - b.green()) <= 3 && std::abs(a.blue() - b.blue()) <= 3;
    };
    for (int segment : {0, 1}) {
        const int x = int(r.left() + (segment == 0 ? 0.25 : 0.75) * r.width());
        const QColor below = image.pixelColor(x, int((yEnvelope + r.bottom()) / 2));
        const QColor above = image.pixelColor(x, int((yEnvelope + r.top()) / 2));
        EXPECT_TRUE(near(below, expected(segment, true)))
            << "segment " << segment << " under the curve: " << below.name().toStdString() << ", expected "
            << expected(segment, true).name().toStdString();
        EXPECT_TRUE(near(above, expected(segment, false)))
            << "segment " << segment << " over the curve: " << above.name().toStdString() << ", expected "
            << expected(segment, false).name().toStdString();
    }
}
