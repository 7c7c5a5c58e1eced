// SPDX-License-Identifier: MIT
#pragma once

#include "core/graph/zeroed_aligned_allocator.h"

#include <cstddef>
#include <vector>

namespace motioncuts {

/// A symmetric N x N matrix whose entries vanish for |i - j| > bandwidth, stored in float.
/// Storage is the upper band row by row: row i holds (i, i), (i, i+1) ... (i, i+bandwidth);
/// slots past the last column are zero. Memory: N * (bandwidth + 1) floats.
class BandedMatrix {
public:
    /// Zero: every entry 0. BandOnly: the slots past each row's last column are 0 and the
    /// band's entries unspecified, for a caller that writes the whole band next (W from w:
    /// a zero fill first is a pass over all of W, 84 MB at 120 fps, whenever the heap reuses
    /// a block).
    enum class Fill { Zero, BandOnly };

    BandedMatrix() = default;
    /// Throws std::invalid_argument on negatives.
    BandedMatrix(int size, int bandwidth, Fill fill = Fill::Zero);

    int size() const { return m_size; }
    int bandwidth() const { return m_bandwidth; }
    int stride() const { return m_bandwidth + 1; }

    /// Entry (i, j), either triangle; 0 outside the band.
    float operator()(int i, int j) const
    {
        if (i > j) { const int t = i; i = j; j = t; }
        return j - i > m_bandwidth ? 0.0f : m_values[std::size_t(i) * std::size_t(stride()) + std::size_t(j - i)];
    }
    /// Upper-band row i: element o is entry (i, i + o), o in [0, bandwidth].
    float* upperRow(int i) { return m_values.data() + std::size_t(i) * std::size_t(stride()); }
    const float* upperRow(int i) const { return m_values.data() + std::size_t(i) * std::size_t(stride()); }

    /// y = A x (both of length size()); accumulates in double.
    void multiply(const double* x, double* y) const;
    /// Row sums (the degrees d_i when the matrix is a graph W).
    std::vector<double> rowSums() const;
    std::size_t memoryBytes() const { return m_values.size() * sizeof(float); }

private:
    int m_size = 0;
    int m_bandwidth = 0;
    // Zero from calloc, not written twice, and 64-byte aligned so that each row sits at the
    // same offset in every allocation (see ZeroedAlignedAllocator).
    std::vector<float, ZeroedAlignedAllocator<float>> m_values;
};

} // namespace motioncuts
