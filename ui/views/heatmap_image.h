// SPDX-License-Identifier: MIT
#pragma once

#include "ui/views/colour_map.h"

#include <QImage>

#include <vector>

namespace motioncuts {

class BandedMatrix;

/// A colour image of a banded similarity matrix W (N x N working frames), downsampled so
/// that it is at most maxPixels on a side. Pixel p covers working frames
/// [p * blockSize, (p + 1) * blockSize) on each axis; its value is the max or the mean of
/// W over that block (zeros outside the band count toward the mean). Built in
/// O(N * bandwidth): only band entries are visited. Row p of the image is matrix row block p
/// (frame i grows downwards), column q is column block q.
class HeatmapImage {
public:
    enum class Reduction { Max, Mean };

    struct Options {
        int maxPixels = 1024;                ///< longest side of the image, >= 1
        Reduction reduction = Reduction::Max; ///< how a block of frames becomes one pixel
        ColourMap::Scale scale = ColourMap::Scale::Linear;
        double logDecades = 4.0;             ///< log scale: decades below the max shown
    };

    HeatmapImage() = default;
    /// Builds from `w`; throws std::invalid_argument if options.maxPixels < 1.
    static HeatmapImage build(const BandedMatrix& w, const Options& options);
    static HeatmapImage build(const BandedMatrix& w) { return build(w, Options{}); }

    bool isNull() const { return m_image.isNull(); }
    const QImage& image() const { return m_image; } ///< Format_RGB32, pixels() x pixels()
    int pixels() const { return m_pixels; }          ///< image side in pixels
    int blockSize() const { return m_blockSize; }    ///< working frames per pixel (>= 1)
    int frameCount() const { return m_frameCount; }  ///< N
    /// The colour map used (range = [0, max W]); drives the legend.
    const ColourMap& colourMap() const { return m_colourMap; }
    /// Reduced value of pixel (row, column) before colouring.
    float reducedValue(int row, int column) const;

private:
    QImage m_image;
    std::vector<float> m_reduced; // pixels x pixels, row-major
    int m_pixels = 0;
    int m_blockSize = 1;
    int m_frameCount = 0;
    ColourMap m_colourMap;
};

} // namespace motioncuts
