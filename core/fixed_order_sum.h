// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>

namespace motioncuts {

/// Sum of v[0, count) in double, in a fixed order (four interleaved partial sums): the same
/// bits wherever v sits in memory, and not one latency-bound chain of additions. Results
/// that must be reproduced exactly elsewhere (CutWindowNcut against contiguousNcutValue,
/// WindowedRows' blocks against its whole matrix) rely on this order.
template <typename T>
double fixedOrderSum(const T* v, std::ptrdiff_t count)
{
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
    std::ptrdiff_t i = 0;
    for (; i + 4 <= count; i += 4) {
        a0 += v[i];
        a1 += v[i + 1];
        a2 += v[i + 2];
        a3 += v[i + 3];
    }
    for (; i < count; ++i)
        a0 += v[i];
    return (a0 + a1) + (a2 + a3);
}

} // namespace motioncuts
