// SPDX-License-Identifier: MIT
#include "core/segment/cut_window_ncut.h"

#include "core/segment/contiguous_ncut_sum.h"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace motioncuts {

CutWindowNcut::CutWindowNcut(const BandedMatrix& W, const std::vector<std::pair<int, int>>& cutWindows)
    : m_size(W.size())
    , m_bandwidth(W.bandwidth())
    , m_windows(cutWindows)
{
    const int n = m_size, b = m_bandwidth;
    // A row's contribution depends on the cuts when a cut may fall at or before it and after
    // its segment's start (it is inside a window) or inside its band (within b before one).
    std::vector<char> depends(std::size_t(n), 0);
    for (const auto& [first, last] : m_windows) {
        if (first < 1 || last < first || last >= n)
            throw std::invalid_argument("CutWindowNcut: cut window [" + std::to_string(first) + ", "
                                        + std::to_string(last) + "] is not inside (0, " + std::to_string(n) + ")");
        for (int i = std::max(0, first - b); i < last; ++i)
            depends[std::size_t(i)] = 1;
    }
    m_keptRow.assign(std::size_t(n), -1);
    m_inner.assign(std::size_t(n), {0.0, 0.0});
    const std::size_t stride = std::size_t(W.stride());
    int kept = 0;
    for (int i = 0; i < n; ++i)
        kept += depends[std::size_t(i)];
    m_rows.resize(std::size_t(kept) * stride);
    kept = 0;
    for (int i = 0; i < n; ++i) {
        const float* row = W.upperRow(i);
        if (depends[std::size_t(i)]) {
            std::copy(row, row + stride, m_rows.begin() + std::ptrdiff_t(std::size_t(kept) * stride));
            m_keptRow[std::size_t(i)] = kept++;
        } else {
            m_inner[std::size_t(i)] = {double(row[0]), detail::rowSum(row + 1, std::min(b, n - 1 - i))};
        }
    }
}

double CutWindowNcut::operator()(const std::vector<int>& cuts) const
{
    if (cuts.size() != m_windows.size())
        throw std::invalid_argument("CutWindowNcut: " + std::to_string(cuts.size()) + " cuts for "
                                    + std::to_string(m_windows.size()) + " windows");
    int previous = 0;
    for (std::size_t c = 0; c < cuts.size(); ++c) {
        if (cuts[c] <= previous || cuts[c] < m_windows[c].first || cuts[c] > m_windows[c].second)
            throw std::invalid_argument("CutWindowNcut: cut " + std::to_string(cuts[c]) + " is outside its window ["
                                        + std::to_string(m_windows[c].first) + ", "
                                        + std::to_string(m_windows[c].second) + "] or not after the previous cut");
        previous = cuts[c];
    }
    const std::size_t stride = std::size_t(m_bandwidth) + 1;
    return detail::contiguousNcutSum(
        m_size, m_bandwidth, cuts,
        [&](int i) -> const float* {
            const int k = m_keptRow[std::size_t(i)];
            return k < 0 ? nullptr : m_rows.data() + std::size_t(k) * stride;
        },
        [&](int i) { return m_inner[std::size_t(i)]; });
}

std::size_t CutWindowNcut::memoryBytes() const
{
    return m_rows.size() * sizeof(float) + m_inner.size() * sizeof(m_inner[0]) + m_keptRow.size() * sizeof(int);
}

} // namespace motioncuts
