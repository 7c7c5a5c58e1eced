// SPDX-License-Identifier: MIT
#pragma once

#include "core/graph/banded_matrix.h"

#include <utility>
#include <vector>

namespace motioncuts {

/// contiguousNcutValue(W, cuts) for any cuts inside fixed windows, kept without W: a run whose
/// cuts are refined on another graph reports their Ncut on W, and with this W can be freed
/// before the refinement's graph is built (at an hour of capture each is 0.6 GB).
///
/// Keeps the rows whose contribution depends on where the cuts fall (those within a window, or
/// within the bandwidth before one) and, for every other row, only its diagonal entry and the
/// sum of its band, which lies in its own segment whatever the cuts. The value is the same
/// bits as contiguousNcutValue on W (the same row loop, contiguous_ncut_sum.h). Memory: the
/// kept rows, about (bandwidth + window width) x (bandwidth + 1) floats per window.
class CutWindowNcut {
public:
    /// cutWindows: inclusive [first, last] per cut, in working frames, as ExactNcutParams's.
    CutWindowNcut(const BandedMatrix& W, const std::vector<std::pair<int, int>>& cutWindows);

    /// Throws std::invalid_argument when the cuts are not strictly increasing inside (0, N),
    /// their count is not the windows', or a cut lies outside its window.
    double operator()(const std::vector<int>& cuts) const;

    std::size_t memoryBytes() const;

private:
    int m_size = 0;
    int m_bandwidth = 0;
    std::vector<std::pair<int, int>> m_windows;
    std::vector<int> m_keptRow;       ///< per row: its index among the kept rows, or -1
    std::vector<float> m_rows;        ///< the kept rows' upper bands, (bandwidth + 1) each
    std::vector<std::pair<double, double>> m_inner; ///< per row not kept: diagonal, band sum
};

} // namespace motioncuts
