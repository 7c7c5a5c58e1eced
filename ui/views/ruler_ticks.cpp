// SPDX-License-Identifier: MIT
#include "ui/views/ruler_ticks.h"

#include <algorithm>
#include <cmath>

namespace motioncuts {

double RulerTicks::step(double seconds, double barWidth)
{
    const double pixelsPerSecond = barWidth / std::max(1e-9, seconds);
    double step = 1.0;
    for (double candidate : {1.0, 2.0, 5.0, 10.0, 15.0, 30.0, 60.0, 120.0, 300.0, 600.0, 900.0, 1800.0, 3600.0})
        if ((step = candidate) * pixelsPerSecond >= kSpacing)
            break;
    return step;
}

std::vector<RulerTicks::Tick> RulerTicks::layout(double seconds, double barLeft, double barWidth, double widgetWidth,
                                                 double labelHeight, const std::function<double(const QString&)>& textWidth)
{
    std::vector<Tick> ticks;
    if (!(seconds > 0.0) || !(barWidth > 0.0))
        return ticks;
    const double every = step(seconds, barWidth);
    const double pixelsPerSecond = barWidth / seconds;
    double previousRight = -kGap;
    for (int i = 0; i * every <= seconds + 1e-9; ++i) {
        Tick tick;
        tick.seconds = i * every;
        tick.x = barLeft + tick.seconds * pixelsPerSecond;
        const int whole = int(std::lround(tick.seconds));
        tick.text = QStringLiteral("%1:%2").arg(whole / 60).arg(whole % 60, 2, 10, QLatin1Char('0'));
        const double width = std::min(textWidth(tick.text), widgetWidth);
        const double left = std::clamp(tick.x - width / 2.0, 0.0, std::max(0.0, widgetWidth - width));
        if (left >= previousRight + kGap) {
            tick.label = QRectF(left, 0.0, width, labelHeight);
            previousRight = left + width;
        }
        ticks.push_back(tick);
    }
    return ticks;
}

} // namespace motioncuts
