// SPDX-License-Identifier: MIT
#pragma once

#include <QRgb>

#include <array>

namespace motioncuts {

/// Maps a scalar range onto viridis (perceptually uniform, monotone luminance, readable in
/// grey scale and by colour-blind viewers). Linear: t = (v - min) / (max - min).
/// Log: t = log(v / floor) / log(max / floor) with floor = max * 10^-decades, so values at or
/// below the floor (and zeros) map to the dark end. Values outside the range are clamped.
class ColourMap {
public:
    enum class Scale { Linear, Log };

    ColourMap() = default;
    /// Throws std::invalid_argument when max < min, or decades <= 0 for the log scale.
    ColourMap(double minValue, double maxValue, Scale scale = Scale::Linear, double logDecades = 4.0);

    double minValue() const { return m_min; }
    double maxValue() const { return m_max; }
    Scale scale() const { return m_scale; }
    /// Smallest value the log scale tells apart from zero (max * 10^-decades).
    double logFloor() const { return m_logFloor; }

    /// Position of `value` on the map, in [0, 1].
    double normalise(double value) const;
    /// The value at map position t in [0, 1] (inverse of normalise; used for legend labels).
    double valueAt(double t) const;
    /// Colour of `value` (opaque ARGB32).
    QRgb map(double value) const { return viridis(normalise(value)); }

    /// Viridis at t in [0, 1] (clamped), from a 256-entry table.
    static QRgb viridis(double t);

private:
    double m_min = 0.0;
    double m_max = 1.0;
    Scale m_scale = Scale::Linear;
    double m_logFloor = 1e-4;
};

} // namespace motioncuts
