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
    const int n = m_size;
    const int b = m_bandwidth;
    // Two rows at a time: their upper parts overlap on all but one column, so each x[j] is
    // loaded and each y[j] read and written once for both (the product is bound by those
    // streams). Each y[j] still receives row i's term before row i + 1's, as one row at a
    // time gives it. The sums into y[i] are vectorised (lanes summed at the end: the order,
    // not the precision, changes): the strict left-to-right sum made a spectral solve 3x
    // (4,579 frames) to 6x (1,145) slower, and its cuts on the shared clips are the same.
    int i = 0;
    for (; i + 1 < n; i += 2) {
        const float* r0 = upperRow(i);
        const float* r1 = upperRow(i + 1);
        const int last0 = std::min(b, n - 1 - i);     // row i reaches column i + last0
        const int last1 = std::min(b, n - 2 - i);     // row i + 1 reaches column i + 1 + last1
        const double x0 = x[i], x1 = x[i + 1];
        // Column i + 1: row i's first off-diagonal entry and row i + 1's diagonal.
        double acc0 = last0 >= 1 ? double(r0[1]) * x[i + 1] : 0.0;
        if (last0 >= 1)
            y[i + 1] += double(r0[1]) * x0;
        double acc1 = 0.0;
        // Columns both rows reach: i + 2 .. i + min(last0, 1 + last1).
        const int common = std::min(last0, 1 + last1);
#pragma omp simd reduction(+ : acc0, acc1)
        for (int j = i + 2; j <= i + common; ++j) {
            const double v0 = r0[j - i], v1 = r1[j - i - 1];
            acc0 += v0 * x[j];
            acc1 += v1 * x[j];
            y[j] = (y[j] + v0 * x0) + v1 * x1;
        }
        // The one column only row i + 1 reaches (when its band is not cut by the matrix end);
        // its off-diagonal entries start at column i + 2.
        for (int j = std::max(i + common + 1, i + 2); j <= i + 1 + last1; ++j) {
            const double v1 = r1[j - i - 1];
            acc1 += v1 * x[j];
            y[j] += v1 * x1;
        }
        y[i] += double(r0[0]) * x0 + acc0;
        y[i + 1] += double(r1[0]) * x1 + acc1;
    }
    for (; i < n; ++i) // the last row when n is odd: its band is empty
        y[i] += double(upperRow(i)[0]) * x[i];
}

std::vector<double> BandedMatrix::rowSums() const
{
    std::vector<double> ones(std::size_t(m_size), 1.0);
    std::vector<double> sums(std::size_t(m_size), 0.0);
    multiply(ones.data(), sums.data());
    return sums;
}

} // namespace motioncuts
