// SPDX-License-Identifier: MIT
#pragma once

#include <QRectF>
#include <QString>

#include <functional>
#include <vector>

namespace motioncuts {

/// The timeline's ruler: ticks every "nice" number of seconds (1 s up to an hour), as few as
/// keep them kSpacing pixels apart, and the labels that fit. A label is centred on its tick,
/// kept inside the widget at both ends, and left out where it would come closer than kGap to
/// the label before it (the last tick, pushed inside the widget's right end).
class RulerTicks {
public:
    static constexpr double kSpacing = 60.0; ///< least distance between ticks, pixels
    static constexpr double kGap = 6.0;      ///< least space between two labels, pixels

    struct Tick {
        double seconds = 0.0;
        double x = 0.0;   ///< widget pixels
        QString text;     ///< "m:ss"
        QRectF label;     ///< where the text goes (its own width); empty: drawn without it
    };

    /// Ticks for a clip of `seconds` drawn over [barLeft, barLeft + barWidth) of a widget
    /// `widgetWidth` pixels wide; `textWidth` measures a label in the ruler's font.
    static std::vector<Tick> layout(double seconds, double barLeft, double barWidth, double widgetWidth,
                                    double labelHeight, const std::function<double(const QString&)>& textWidth);

    /// The step between ticks, in seconds.
    static double step(double seconds, double barWidth);
};

} // namespace motioncuts
