// SPDX-License-Identifier: MIT
#include "ui/views/colour_map.h"

#include <QColor>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motioncuts {

namespace {
// matplotlib's viridis sampled at 11 even stops (as in R's viridisLite::viridis(11)).
// Between stops we interpolate in linear light, where luminance is linear, so the table's
// luminance rises monotonically (interpolating sRGB values directly dips slightly near 0.37).
constexpr std::array<QRgb, 11> kStops = {
    0x440154, 0x482576, 0x414487, 0x35608D, 0x2A788E, 0x21908C,
    0x22A884, 0x43BF71, 0x7AD151, 0xBBDF27, 0xFDE725,
};

double toLinear(int v)
{
    const double s = v / 255.0;
    return s <= 0.04045 ? s / 12.92 : std::pow((s + 0.055) / 1.055, 2.4);
}

int toSrgb(double l)
{
    const double s = l <= 0.0031308 ? l * 12.92 : 1.055 * std::pow(l, 1.0 / 2.4) - 0.055;
    return std::clamp(int(std::lround(s * 255.0)), 0, 255);
}

std::array<QRgb, 256> buildTable()
{
    std::array<QRgb, 256> table{};
    for (int k = 0; k < 256; ++k) {
        const double x = k / 255.0 * double(kStops.size() - 1);
        const int i = std::min(int(x), int(kStops.size()) - 2);
        const double f = x - i;
        const QRgb a = kStops[std::size_t(i)], b = kStops[std::size_t(i + 1)];
        auto mix = [f](int ca, int cb) { return toSrgb(toLinear(ca) + (toLinear(cb) - toLinear(ca)) * f); };
        table[std::size_t(k)] = qRgb(mix(qRed(a), qRed(b)), mix(qGreen(a), qGreen(b)), mix(qBlue(a), qBlue(b)));
    }
    return table;
}
} // namespace

ColourMap::ColourMap(double minValue, double maxValue, Scale scale, double logDecades)
    : m_min(minValue), m_max(maxValue), m_scale(scale)
{
    if (!(maxValue >= minValue)) throw std::invalid_argument("ColourMap: max must be >= min");
    if (scale == Scale::Log && !(logDecades > 0.0)) throw std::invalid_argument("ColourMap: log decades must be > 0");
    m_logFloor = maxValue > 0.0 ? maxValue * std::pow(10.0, -logDecades) : 0.0;
}

double ColourMap::normalise(double value) const
{
    if (!std::isfinite(value)) return 0.0;
    if (m_scale == Scale::Log) {
        if (m_max <= 0.0 || value <= m_logFloor) return 0.0;
        return std::clamp(std::log(value / m_logFloor) / std::log(m_max / m_logFloor), 0.0, 1.0);
    }
    if (m_max == m_min) return value >= m_max ? 1.0 : 0.0;
    return std::clamp((value - m_min) / (m_max - m_min), 0.0, 1.0);
}

double ColourMap::valueAt(double t) const
{
    t = std::clamp(t, 0.0, 1.0);
    if (m_scale == Scale::Log) return m_max <= 0.0 ? 0.0 : m_logFloor * std::pow(m_max / m_logFloor, t);
    return m_min + t * (m_max - m_min);
}

QRgb ColourMap::viridis(double t)
{
    static const std::array<QRgb, 256> table = buildTable();
    if (!(t > 0.0)) return table[0] | 0xFF000000u;
    const int k = std::min(255, int(t * 255.0 + 0.5));
    return table[std::size_t(k)] | 0xFF000000u;
}

} // namespace motioncuts
