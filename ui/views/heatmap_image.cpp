// SPDX-License-Identifier: MIT
#include "ui/views/heatmap_image.h"

#include "core/graph/banded_matrix.h"

#include <algorithm>
#include <stdexcept>

namespace motioncuts {

HeatmapImage HeatmapImage::build(const BandedMatrix& w, const Options& options)
{
    if (options.maxPixels < 1) throw std::invalid_argument("HeatmapImage: maxPixels must be >= 1");
    HeatmapImage out;
    const int n = w.size();
    out.m_frameCount = n;
    if (n == 0) return out;

    const int block = (n + options.maxPixels - 1) / options.maxPixels;
    const int side = (n + block - 1) / block;
    out.m_blockSize = block;
    out.m_pixels = side;
    out.m_reduced.assign(std::size_t(side) * std::size_t(side), 0.0f);
    float* acc = out.m_reduced.data();
    const bool useMax = options.reduction == Reduction::Max;
    const int band = w.bandwidth();

    float maxValue = 0.0f;
    for (int i = 0; i < n; ++i) {
        const float* row = w.upperRow(i);
        const int last = std::min(band, n - 1 - i);
        const std::size_t pi = std::size_t(i / block);
        for (int o = 0; o <= last; ++o) {
            const float v = row[o];
            if (v == 0.0f) continue;
            maxValue = std::max(maxValue, v);
            const std::size_t pj = std::size_t((i + o) / block);
            float& upper = acc[pi * std::size_t(side) + pj];
            float& lower = acc[pj * std::size_t(side) + pi];
            if (useMax) {
                upper = std::max(upper, v);
                lower = std::max(lower, v);
            } else {
                // Entry (i, j) and its mirror (j, i); the diagonal entry exists once.
                upper += v;
                if (o != 0) lower += v;
            }
        }
    }
    if (!useMax) {
        for (int p = 0; p < side; ++p) {
            const int rows = std::min(block, n - p * block);
            for (int q = 0; q < side; ++q) {
                const int cols = std::min(block, n - q * block);
                acc[std::size_t(p) * std::size_t(side) + std::size_t(q)] /= float(rows * cols);
            }
        }
    }

    out.m_colourMap = ColourMap(0.0, double(maxValue), options.scale, options.logDecades);
    QImage image(side, side, QImage::Format_RGB32);
    const ColourMap& map = out.m_colourMap;
    for (int p = 0; p < side; ++p) {
        auto* line = reinterpret_cast<QRgb*>(image.scanLine(p));
        const float* values = acc + std::size_t(p) * std::size_t(side);
        for (int q = 0; q < side; ++q) line[q] = map.map(double(values[q]));
    }
    out.m_image = std::move(image);
    return out;
}

float HeatmapImage::reducedValue(int row, int column) const
{
    if (row < 0 || column < 0 || row >= m_pixels || column >= m_pixels)
        throw std::invalid_argument("HeatmapImage::reducedValue: pixel out of range");
    return m_reduced[std::size_t(row) * std::size_t(m_pixels) + std::size_t(column)];
}

} // namespace motioncuts
