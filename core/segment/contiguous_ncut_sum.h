// SPDX-License-Identifier: MIT
#pragma once

#include "core/fixed_order_sum.h"

#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

// Internal to core/segment: the row loop shared by contiguousNcutValue and CutWindowNcut, so
// that both give the same bits for the same cuts.
namespace motioncuts::detail {

/// The row sums contiguousNcutValue adds (see fixedOrderSum).
inline double rowSum(const float* v, int count) { return fixedOrderSum(v, count); }

/// Ncut of the contiguous segmentation `cuts` (validated by the caller) of an n-frame graph of
/// bandwidth b. rowAt(i) is row i's upper band, or nullptr for a row whose whole band lies in
/// its own segment: then inner(i) gives (its diagonal entry, rowSum of its entries 1..last),
/// which is all such a row adds.
template <typename RowAt, typename Inner>
double contiguousNcutSum(int n, int b, const std::vector<int>& cuts, const RowAt& rowAt, const Inner& inner)
{
    // Row i of segment [s, e): its upper entries up to column e - 1 are within the segment,
    // the rest cross to later segments. Two plain partial sums per row, no label lookups.
    std::vector<double> volume(cuts.size() + 1, 0.0), within(cuts.size() + 1, 0.0);
    std::size_t segment = 0;
    for (int i = 0; i < n; ++i) {
        while (segment < cuts.size() && i >= cuts[segment])
            ++segment;
        const float* row = rowAt(i);
        if (!row) {
            const auto [diagonal, in] = inner(i);
            const double out = 0.0; // as rowSum of no entries
            within[segment] += diagonal + 2.0 * in;
            volume[segment] += diagonal + 2.0 * in + out;
            continue;
        }
        const int end = segment < cuts.size() ? cuts[segment] : n;
        const int last = std::min(b, n - 1 - i);
        const int inside = std::min(last, end - 1 - i); // entries 1..inside stay in the segment
        const double in = rowSum(row + 1, inside);
        const double out = rowSum(row + 1 + inside, last - inside);
        within[segment] += row[0] + 2.0 * in;
        volume[segment] += row[0] + 2.0 * in + out;
        // The crossing entries (i, j >= end) add to the volumes of the later segments.
        std::size_t later = segment + 1;
        int o = inside + 1;
        while (o <= last) {
            const int segEnd = later < cuts.size() ? cuts[later] : n;
            const int upTo = std::min(last, segEnd - 1 - i);
            volume[later] += rowSum(row + o, upTo - o + 1);
            o = upTo + 1;
            ++later;
        }
    }
    double ncut = 0.0;
    for (std::size_t k = 0; k < volume.size(); ++k)
        if (volume[k] > 0.0)
            ncut += (volume[k] - within[k]) / volume[k];
    return ncut;
}

} // namespace motioncuts::detail
