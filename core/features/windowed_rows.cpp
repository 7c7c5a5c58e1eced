// SPDX-License-Identifier: MIT
#include "core/features/windowed_rows.h"

#include "core/fixed_order_sum.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace motioncuts {

namespace {

constexpr double kConstantSpread = 1e-9; // standardiseColumns' default epsilon

/// Population standard deviation about `mean`, in the same fixed order.
double spreadOf(const double* x, Eigen::Index n, double mean)
{
    double a0 = 0.0, a1 = 0.0, a2 = 0.0, a3 = 0.0;
    Eigen::Index i = 0;
    for (; i + 4 <= n; i += 4) {
        const double d0 = x[i] - mean, d1 = x[i + 1] - mean, d2 = x[i + 2] - mean, d3 = x[i + 3] - mean;
        a0 += d0 * d0;
        a1 += d1 * d1;
        a2 += d2 * d2;
        a3 += d3 * d3;
    }
    for (; i < n; ++i) {
        const double d0 = x[i] - mean;
        a0 += d0 * d0;
    }
    return std::sqrt(((a0 + a1) + (a2 + a3)) / double(n));
}

} // namespace

WindowedRows::WindowedRows(const Eigen::MatrixXd& base, const std::vector<std::string>& baseNames, double fps,
                           double windowSeconds)
    : m_base(base)
    , m_n(base.rows())
    , m_d(base.cols())
    , m_half(std::max(1, int(std::lround(0.5 * windowSeconds * fps))))
{
    const std::size_t columns = std::size_t(2 * m_d);
    m_mean.assign(columns, 0.0);
    m_scale.assign(columns, 0.0);
    m_kept.assign(columns, -1);
    m_sum.resize(kGroup * (std::size_t(m_n) + 1));
    m_sumSq.resize(kGroup * (std::size_t(m_n) + 1));
    m_values.resize(std::size_t(m_n));
    m_spreads.resize(std::size_t(m_n));

    // Pass 1: each windowed column's mean and spread (z-scoring), one base column at a time,
    // and the covariance's sample rows where the PCA takes its Gram path (fillSampled).
    const Eigen::Index step = sampleStep(), sampledRows = sampleCount();
    if (step > 1 && sampledRows < Eigen::Index(columns))
        m_sampled.resize(sampledRows, Eigen::Index(columns));
    std::vector<double> spread(columns, 0.0);
    forEachColumn(0, m_n, false, [&](Eigen::Index c, double* means, double* spreads) {
        for (const auto& [column, values] : {std::pair{c, means}, std::pair{m_d + c, spreads}}) {
            const double mean = fixedOrderSum(values, m_n) / double(m_n);
            m_mean[std::size_t(column)] = mean;
            spread[std::size_t(column)] = spreadOf(values, m_n, mean);
            if (m_sampled.size() > 0)
                m_sampled.col(column) = Eigen::Map<const Eigen::VectorXd, 0, Eigen::InnerStride<>>(
                    values, sampledRows, Eigen::InnerStride<>(step));
        }
    });
    // Each half is one block of unit total variance: 1 / sqrt(its varying columns) on top of
    // the z-score. Kept columns keep their order (means, then spreads).
    for (int half = 0; half < 2; ++half) {
        Eigen::Index varying = 0;
        for (Eigen::Index c = half * m_d; c < (half + 1) * m_d; ++c)
            varying += spread[std::size_t(c)] > kConstantSpread ? 1 : 0;
        const double blockScale = varying > 0 ? 1.0 / std::sqrt(double(varying)) : 1.0;
        for (Eigen::Index c = half * m_d; c < (half + 1) * m_d; ++c) {
            if (!(spread[std::size_t(c)] > kConstantSpread))
                continue;
            m_scale[std::size_t(c)] = blockScale / spread[std::size_t(c)];
            m_kept[std::size_t(c)] = Eigen::Index(m_names.size());
            m_names.push_back((half == 0 ? "mean " : "std ") + baseNames[std::size_t(c - half * m_d)]);
        }
    }
    // A normalised column's mean is 0 up to rounding (~1e-17 of a unit spread), so the PCA
    // centres on 0: no second pass over the columns for means that round to nothing in float.
    m_columnMeans = Eigen::RowVectorXd::Zero(cols());
    m_carrySum.assign(std::size_t(m_d), 0.0);
    m_carrySumSq.assign(std::size_t(m_d), 0.0);
}

template <typename Visit>
void WindowedRows::forEachColumn(Eigen::Index first, Eigen::Index last, bool carried, const Visit& visit) const
{
    // Prefix indices [lo, hi] cover every window of rows [first, last).
    const Eigen::Index lo = std::max<Eigen::Index>(0, first - m_half), hi = std::min<Eigen::Index>(m_n, last + m_half);
    const Eigen::Index nextLo = std::max<Eigen::Index>(0, last - m_half);
    const std::size_t stride = std::size_t(m_n) + 1;
    for (Eigen::Index c0 = 0; c0 < m_d; c0 += kGroup) {
        const int group = int(std::min<Eigen::Index>(kGroup, m_d - c0));
        // Four columns' running sums side by side, in registers: one column's additions form a
        // chain each waiting for the last, so interleaving four hides that latency. Each
        // column's sums are still the same additions in the same order.
        double s[kGroup] = {}, q[kGroup] = {};
        const double* x[kGroup];
        for (int k = 0; k < kGroup; ++k) {
            const Eigen::Index c = c0 + std::min(k, group - 1);
            x[k] = m_base.col(c).data();
            if (carried && k < group) {
                s[k] = m_carrySum[std::size_t(c)];
                q[k] = m_carrySumSq[std::size_t(c)];
            }
        }
        double* sum = m_sum.data();
        double* sumSq = m_sumSq.data();
        for (int k = 0; k < kGroup; ++k) {
            sum[std::size_t(k) * stride] = s[k];
            sumSq[std::size_t(k) * stride] = q[k];
        }
        for (Eigen::Index i = lo; i < hi; ++i) {
            const std::size_t at = std::size_t(i - lo + 1);
            for (int k = 0; k < kGroup; ++k) {
                s[k] = s[k] + x[k][i];
                q[k] = q[k] + x[k][i] * x[k][i];
                sum[std::size_t(k) * stride + at] = s[k];
                sumSq[std::size_t(k) * stride + at] = q[k];
            }
        }
        for (int k = 0; k < group; ++k) {
            const Eigen::Index c = c0 + k;
            const double* columnSum = sum + std::size_t(k) * stride;
            const double* columnSumSq = sumSq + std::size_t(k) * stride;
            windowValues(columnSum, columnSumSq, lo, first, last, m_values.data(), m_spreads.data());
            if (carried) {
                m_carrySum[std::size_t(c)] = columnSum[nextLo - lo];
                m_carrySumSq[std::size_t(c)] = columnSumSq[nextLo - lo];
            }
            visit(c, m_values.data(), m_spreads.data());
        }
    }
}

void WindowedRows::windowValues(const double* sum, const double* sumSq, Eigen::Index offset, Eigen::Index first,
                                Eigen::Index last, double* mean, double* spread) const
{
    const Eigen::Index h = m_half, n = m_n;
    // Rows whose window is whole, [h, n - h), in a loop the compiler vectorises (no clamping);
    // the clipped ends with the same expression. Sums are scaled by the window's reciprocal:
    // two divisions per value took ~5 % of the windowed features. The square roots after, as
    // one array expression (std::sqrt, errno-setting, stops GCC vectorising the loops).
    auto clipped = [&](Eigen::Index i) {
        const Eigen::Index a = std::max<Eigen::Index>(0, i - h) - offset;
        const Eigen::Index b = std::min<Eigen::Index>(n, i + h + 1) - offset;
        const double inverseCount = 1.0 / double(b - a);
        const double mi = (sum[b] - sum[a]) * inverseCount;
        const double m2 = (sumSq[b] - sumSq[a]) * inverseCount;
        mean[i - first] = mi;
        spread[i - first] = std::max(m2 - mi * mi, 0.0);
    };
    const Eigen::Index wholeBegin = std::clamp(h, first, last);
    const Eigen::Index wholeEnd = std::clamp(n - h, wholeBegin, last);
    for (Eigen::Index i = first; i < wholeBegin; ++i)
        clipped(i);
    const double inverseCount = 1.0 / double(2 * h + 1);
    const double* sumA = sum + (wholeBegin - h - offset);
    const double* sumB = sum + (wholeBegin + h + 1 - offset);
    const double* sumSqA = sumSq + (wholeBegin - h - offset);
    const double* sumSqB = sumSq + (wholeBegin + h + 1 - offset);
    double* meanOut = mean + (wholeBegin - first);
    double* spreadOut = spread + (wholeBegin - first);
    for (Eigen::Index k = 0; k < wholeEnd - wholeBegin; ++k) {
        const double mi = (sumB[k] - sumA[k]) * inverseCount;
        const double m2 = (sumSqB[k] - sumSqA[k]) * inverseCount;
        meanOut[k] = mi;
        spreadOut[k] = std::max(m2 - mi * mi, 0.0);
    }
    for (Eigen::Index i = wholeEnd; i < last; ++i)
        clipped(i);
    Eigen::Map<Eigen::ArrayXd> variances(spread, last - first);
    variances = variances.sqrt();
}

Eigen::Index WindowedRows::covarianceStep() const
{
    return std::max(1, m_half / 2);
}

Eigen::MatrixXd WindowedRows::materialise() const
{
    Eigen::MatrixXd out(m_n, cols());
    forEachColumn(0, m_n, false, [&](Eigen::Index c, double* means, double* spreads) {
        for (const auto& [column, values] : {std::pair{c, means}, std::pair{m_d + c, spreads}}) {
            const Eigen::Index k = m_kept[std::size_t(column)];
            if (k < 0)
                continue;
            const double mean = m_mean[std::size_t(column)], scale = m_scale[std::size_t(column)];
            double* o = out.col(k).data();
            for (Eigen::Index i = 0; i < m_n; ++i)
                o[i] = (values[i] - mean) * scale;
        }
    });
    return out;
}

bool WindowedRows::fillSampled(Eigen::MatrixXf& sampled)
{
    if (m_sampled.size() == 0 || sampled.rows() != m_sampled.rows() || sampled.cols() != cols())
        return false;
    std::vector<double> values(std::size_t(m_sampled.rows()));
    for (Eigen::Index column = 0; column < m_sampled.cols(); ++column) {
        const Eigen::Index k = m_kept[std::size_t(column)];
        if (k < 0)
            continue;
        // fill's expressions and roundings, in its two loops.
        const double mean = m_mean[std::size_t(column)], scale = m_scale[std::size_t(column)];
        const double* raw = m_sampled.col(column).data();
        for (std::size_t i = 0; i < values.size(); ++i)
            values[i] = (raw[i] - mean) * scale;
        const double centre = m_columnMeans[k];
        float* o = sampled.col(k).data();
        for (std::size_t i = 0; i < values.size(); ++i)
            o[i] = float(values[i] - centre);
    }
    m_sampled = Eigen::MatrixXd();
    return true;
}

void WindowedRows::fill(Eigen::Index first, Eigen::MatrixXf& block)
{
    if (first == 0) {
        m_nextRow = 0;
        std::fill(m_carrySum.begin(), m_carrySum.end(), 0.0);
        std::fill(m_carrySumSq.begin(), m_carrySumSq.end(), 0.0);
    }
    const Eigen::Index count = block.rows(), last = first + count;
    if (first != m_nextRow || last > m_n || block.cols() != cols())
        throw std::logic_error("WindowedRows::fill: blocks must come in row order from row 0 and fit the matrix");
    // The prefix sums are carried from the previous block, so each is the same sequence of
    // additions as in one pass over the column.
    forEachColumn(first, last, true, [&](Eigen::Index c, double* means, double* spreads) {
        for (const auto& [column, values] : {std::pair{c, means}, std::pair{m_d + c, spreads}}) {
            const Eigen::Index k = m_kept[std::size_t(column)];
            if (k < 0)
                continue;
            const double mean = m_mean[std::size_t(column)], scale = m_scale[std::size_t(column)];
            // Normalised as materialise() does, stored, then centred: two loops, so the compiler
            // cannot fuse the two roundings into one (an FMA would change the bits).
            for (Eigen::Index i = 0; i < count; ++i)
                values[i] = (values[i] - mean) * scale;
            const double centre = m_columnMeans[k];
            float* o = block.col(k).data();
            for (Eigen::Index i = 0; i < count; ++i)
                o[i] = float(values[i] - centre);
        }
    });
    m_nextRow = last;
}

} // namespace motioncuts
