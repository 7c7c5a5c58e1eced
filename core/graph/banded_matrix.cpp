// SPDX-License-Identifier: MIT
#include "core/graph/banded_matrix.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace motioncuts {

BandedMatrix::BandedMatrix(int size, int bandwidth, Fill fill)
    : m_size(size)
    , m_bandwidth(std::min(bandwidth, std::max(size - 1, 0)))
    , m_values(ZeroedAlignedAllocator<float>(fill == Fill::Zero))
{
    if (size < 0 || bandwidth < 0)
        throw std::invalid_argument("BandedMatrix: negative size " + std::to_string(size) + " or bandwidth "
                                    + std::to_string(bandwidth));
    m_values.resize(std::size_t(m_size) * std::size_t(stride())); // zeros from calloc, or as malloc left them
    if (fill == Fill::BandOnly)
        for (int i = std::max(0, m_size - m_bandwidth); i < m_size; ++i) {
            float* row = upperRow(i);
            std::fill(row + (m_size - i), row + stride(), 0.0f); // past column N - 1
        }
}

void BandedMatrix::multiply(const double* x, double* y) const
{
    std::fill(y, y + m_size, 0.0);
    const int b = m_bandwidth;
    for (int i = 0; i < m_size; ++i) {
        const float* row = upperRow(i);
        const int last = std::min(b, m_size - 1 - i);
        const double xi = x[i];
        double acc = 0.0;
        // Upper part contributes to y[i]; its mirror contributes to y[i + o]. The sum is
        // vectorised (lanes summed at the end: the order, not the precision, changes): the
        // strict left-to-right sum made a spectral solve 3x (4,579 frames) to 6x (1,145)
        // slower, and its cuts on the shared clips are the same.
#pragma omp simd reduction(+ : acc)
        for (int o = 1; o <= last; ++o) {
            const double v = row[o];
            acc += v * x[i + o];
            y[i + o] += v * xi;
        }
        y[i] += double(row[0]) * xi + acc;
    }
}

std::vector<double> BandedMatrix::rowSums() const
{
    std::vector<double> ones(std::size_t(m_size), 1.0);
    std::vector<double> sums(std::size_t(m_size), 0.0);
    multiply(ones.data(), sums.data());
    return sums;
}

} // namespace motioncuts
