// SPDX-License-Identifier: MIT
#include "core/eval/sample_summary.h"

#include <array>
#include <cmath>
#include <limits>

namespace motioncuts {

namespace {

/// Two-sided 97.5 % quantile of Student's t with `df` degrees of freedom.
double tQuantile975(std::size_t df)
{
    static constexpr std::array<double, 30> kTable = {12.706, 4.303, 3.182, 2.776, 2.571, 2.447, 2.365, 2.306, 2.262, 2.228,
                                                      2.201,  2.179, 2.160, 2.145, 2.131, 2.120, 2.110, 2.101, 2.093, 2.086,
                                                      2.080,  2.074, 2.069, 2.064, 2.060, 2.056, 2.052, 2.048, 2.045, 2.042};
    if (df >= 1 && df <= kTable.size())
        return kTable[df - 1];
    // Beyond 30: the Cornish-Fisher expansion around the normal quantile, within 1e-3.
    const double z = 1.959964, d = double(df);
    return z + (z * z * z + z) / (4.0 * d) + (5.0 * std::pow(z, 5) + 16.0 * z * z * z + 3.0 * z) / (96.0 * d * d);
}

} // namespace

SampleSummary SampleSummary::of(const std::vector<double>& values)
{
    SampleSummary s;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    double sum = 0.0;
    for (double v : values)
        if (!std::isnan(v)) {
            sum += v;
            ++s.n;
        }
    s.mean = s.n ? sum / double(s.n) : nan;
    if (s.n < 2) {
        s.halfWidth95 = nan;
        return s;
    }
    double squares = 0.0;
    for (double v : values)
        if (!std::isnan(v))
            squares += (v - s.mean) * (v - s.mean);
    const double sd = std::sqrt(squares / double(s.n - 1));
    s.halfWidth95 = tQuantile975(s.n - 1) * sd / std::sqrt(double(s.n));
    return s;
}

} // namespace motioncuts
