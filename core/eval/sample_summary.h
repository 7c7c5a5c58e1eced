// SPDX-License-Identifier: MIT
#pragma once

#include <cstddef>
#include <vector>

namespace motioncuts {

/// Mean of a sample with its 95 % confidence interval (Student's t, two-sided).
struct SampleSummary {
    std::size_t n = 0;
    double mean = 0.0;        ///< NaN for an empty sample
    double halfWidth95 = 0.0; ///< mean +- this; NaN below two values

    static SampleSummary of(const std::vector<double>& values); ///< NaN values are left out
};

} // namespace motioncuts
