// SPDX-License-Identifier: MIT
// The timeline's ruler: steps that keep ticks apart from a second-long clip to an hour, and
// labels that never overlap, also where the last tick's label is pushed inside the widget.
#include "ui/views/ruler_ticks.h"

#include <gtest/gtest.h>

#include <string>

using motioncuts::RulerTicks;

namespace {

/// Labels 7 px per character, like the ruler's small font.
double textWidth(const QString& text)
{
    return 7.0 * text.size();
}

void expectApart(const std::vector<RulerTicks::Tick>& ticks, double widgetWidth, const std::string& what)
{
    double previousRight = -1e9;
    for (const RulerTicks::Tick& tick : ticks) {
        if (tick.label.isEmpty())
            continue;
        EXPECT_GE(tick.label.left(), previousRight + RulerTicks::kGap - 1e-9)
            << what << ": label " << tick.text.toStdString() << " overlaps the one before";
        EXPECT_GE(tick.label.left(), 0.0) << what;
        EXPECT_LE(tick.label.right(), widgetWidth + 1e-9) << what;
        EXPECT_DOUBLE_EQ(tick.label.width(), textWidth(tick.text)) << what;
        previousRight = tick.label.right();
    }
}

TEST(RulerTicks, AnHourOnThePlaybackBarGetsTenMinuteStepsEachLabelled)
{
    // The editor's playback bar is about 480 px wide: an hour is 0.13 px per second, where the
    // 5-minute steps (the largest there were) put ticks 38 px apart and the labels collided.
    const double seconds = 3600.0, barLeft = 10.0, barWidth = 460.0, widgetWidth = 480.0;
    EXPECT_EQ(RulerTicks::step(seconds, barWidth), 600.0);
    const auto ticks = RulerTicks::layout(seconds, barLeft, barWidth, widgetWidth, 14.0, textWidth);
    ASSERT_EQ(ticks.size(), 7u);
    const char* expected[] = {"0:00", "10:00", "20:00", "30:00", "40:00", "50:00", "60:00"};
    for (std::size_t i = 0; i < ticks.size(); ++i) {
        EXPECT_EQ(ticks[i].text.toStdString(), expected[i]);
        EXPECT_FALSE(ticks[i].label.isEmpty()) << expected[i] << " has room";
    }
    EXPECT_DOUBLE_EQ(ticks.back().x, barLeft + barWidth);
    EXPECT_DOUBLE_EQ(ticks.back().label.right(), widgetWidth); // pushed inside the widget
    expectApart(ticks, widgetWidth, "an hour");
}

TEST(RulerTicks, ALabelThatWouldTouchTheOneBeforeIsLeftOut)
{
    // A large font: labels 56 px wide on ticks 60 px apart would touch. Every other one is
    // left out; every tick stays.
    const auto wide = [](const QString& text) { return 14.0 * text.size(); };
    const double seconds = 60.0, barLeft = 10.0, barWidth = 240.0, widgetWidth = 260.0;
    ASSERT_EQ(RulerTicks::step(seconds, barWidth), 15.0);
    const auto ticks = RulerTicks::layout(seconds, barLeft, barWidth, widgetWidth, 14.0, wide);
    ASSERT_EQ(ticks.size(), 5u); // 0:00 0:15 0:30 0:45 1:00
    std::string labelled;
    double previousRight = -1e9;
    for (const RulerTicks::Tick& tick : ticks) {
        if (tick.label.isEmpty())
            continue;
        labelled += tick.text.toStdString() + " ";
        EXPECT_GE(tick.label.left(), previousRight + RulerTicks::kGap);
        EXPECT_LE(tick.label.right(), widgetWidth);
        previousRight = tick.label.right();
    }
    EXPECT_EQ(labelled, "0:00 0:30 1:00 ");
}

TEST(RulerTicks, LabelsStayApartAndInsideAtEveryWidthAndLength)
{
    for (const double width : {100.0, 240.0, 333.0, 480.0, 1000.0, 1920.0})
        for (const double clip : {0.5, 1.0, 7.3, 38.2, 59.9, 61.0, 600.0, 3599.0, 3600.0, 7200.0}) {
            const std::string what = std::to_string(clip) + " s at " + std::to_string(width) + " px";
            const auto ticks = RulerTicks::layout(clip, 10.0, width - 20.0, width, 14.0, textWidth);
            ASSERT_FALSE(ticks.empty()) << what;
            EXPECT_FALSE(ticks.front().label.isEmpty()) << what << ": 0:00 is always labelled";
            expectApart(ticks, width, what);
            for (std::size_t i = 1; i < ticks.size(); ++i) {
                EXPECT_GT(ticks[i].x, ticks[i - 1].x) << what;
                // The step keeps ticks apart unless even an hour per tick cannot.
                if (RulerTicks::step(clip, width - 20.0) < 3600.0) {
                    EXPECT_GE(ticks[i].x - ticks[i - 1].x, RulerTicks::kSpacing - 1e-9) << what;
                }
            }
        }
}

TEST(RulerTicks, NoTicksWithoutAClipOrABar)
{
    EXPECT_TRUE(RulerTicks::layout(0.0, 10.0, 400.0, 420.0, 14.0, textWidth).empty());
    EXPECT_TRUE(RulerTicks::layout(30.0, 10.0, 0.0, 20.0, 14.0, textWidth).empty());
}

} // namespace
