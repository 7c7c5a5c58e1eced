// SPDX-License-Identifier: MIT
#include "core/graph/frame_similarity.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

void checkProgress(const ProgressCallback& progress, double fraction)
{
    if (!reportProgress(progress, fraction))
        throw OperationCancelled{};
}

// Squared distances d2 -> w = exp(factor * d2), factor = -1 / 2h^2, in place: Eigen's
// vectorised float exp (a few ulps).
void toGaussian(Eigen::Map<Eigen::ArrayXf>& entries, float factor)
{
    entries = (entries * factor).exp();
}

// Fills the upper band of `band` with squared distances ||f_i - f_j||^2 using
// ||a-b||^2 = |a|^2 + |b|^2 - 2 a.b, one GEMM per block of rows.
//
// Each block is first shifted by the mean of the frames it touches: distances do not change,
// and the frames of one block, being close in time, get small coordinates, which keeps the
// cancellation in |a|^2 + |b|^2 - 2 a.b small. The products a.b and the sums are in float
// (twice the SIMD width of double: 86_01 at 120 fps, full band, ~30 ms less), the norms summed
// in double and rounded once.
// The error is |d2 - d2_exact| <= (2 gamma_d + 9u) R^2 with u = 2^-24, gamma_d = d u / (1 - d u)
// and R the largest distance of the block's frames from their mean (derivation in
// frame_similarity_test.cpp); w = exp(-d2 / 2h^2) then moves by at most w times that / (2 h^2),
// about 1e-6 relative on motion data: w is stored in float anyway.
//
// With `gaussianFactor` (= -1 / 2h^2, the global kernel once h is known) the band gets
// w = exp(gaussianFactor * d2) directly, while the block is in cache: one pass over the band
// (84 MB for 86_01 at 120 fps) instead of three (distances, median samples, exp).
void squaredDistances(const Eigen::MatrixXd& x, BandedMatrix& band, std::optional<float> gaussianFactor,
                      const ProgressCallback& progress)
{
    const int n = band.size();
    const int m = band.bandwidth();
    if (m == 0)
        return;
    // Block height trades GEMM efficiency (wasted columns: B of B + m) against size.
    const int blockRows = std::clamp(m, 32, 256);
    Eigen::MatrixXf local;
    Eigen::MatrixXf gram;
    Eigen::VectorXf norms;
    for (int r0 = 0; r0 < n; r0 += blockRows) {
        const int rows = std::min(blockRows, n - r0);
        const int cols = std::min(n, r0 + rows + m) - r0;
        const auto frames = x.middleRows(r0, cols);
        local = (frames.rowwise() - frames.colwise().mean()).cast<float>();
        // Norms of the rounded coordinates summed in double, then rounded once.
        norms = local.cast<double>().rowwise().squaredNorm().cast<float>();
        // cols x rows, so that one frame's products with the later frames are contiguous.
        gram.noalias() = local * local.topRows(rows).transpose();
        for (int r = 0; r < rows; ++r) {
            const int i = r0 + r;
            const int last = std::min(m, n - 1 - i);
            if (last < 1)
                continue;
            // Rounding can make d2 slightly negative.
            auto entries = Eigen::Map<Eigen::ArrayXf>(band.upperRow(i) + 1, last);
            entries = (norms.segment(r + 1, last).array() + norms[r] - 2.0f * gram.col(r).segment(r + 1, last).array())
                          .cwiseMax(0.0f);
            if (gaussianFactor)
                toGaussian(entries, *gaussianFactor);
        }
        checkProgress(progress, 0.8 * double(r0 + rows) / double(n));
    }
}

constexpr std::size_t kMedianSamples = 200000;
constexpr std::size_t kCachedBandBytes = std::size_t(8) << 20;

// Calls sample(i, o) for every step-th entry (i, i + o), 1 <= o <= min(m, n - 1 - i), of the
// band in row order, step chosen for at most ~kMedianSamples samples.
template <typename Sample>
void forEachMedianSample(int n, int m, Sample&& sample)
{
    const std::size_t total = std::size_t(n) * std::size_t(m); // upper bound, includes padding
    const std::size_t step = std::max<std::size_t>(1, total / kMedianSamples);
    // Counting down instead of counter % step: a 64-bit division per entry was a fifth of
    // FrameSimilarity::compute when the samples were read from the band.
    std::size_t untilNext = 0;
    for (int i = 0; i < n; ++i) {
        const int last = std::min(m, n - 1 - i);
        std::size_t o = 1 + untilNext;
        for (; o <= std::size_t(last); o += step)
            sample(i, int(o));
        untilNext = o - 1 - std::size_t(std::max(last, 0));
    }
}

double medianOf(std::vector<float>& samples)
{
    if (samples.empty())
        return 0.0;
    const auto mid = samples.begin() + std::ptrdiff_t(samples.size() / 2);
    std::nth_element(samples.begin(), mid, samples.end());
    double median = *mid;
    if (median <= 0.0) {
        // More than half the pairs identical: fall back to the mean positive distance.
        double sum = 0.0;
        int count = 0;
        for (float s : samples)
            if (s > 0.0f) { sum += s; ++count; }
        median = count ? sum / count : 0.0;
    }
    return median;
}

// Median of the squared distances ||f_i - f_j||^2 over 1 <= j - i <= m (the off-diagonal band
// entries), from at most ~kMedianSamples evenly spread samples. Computed directly (in double,
// from the features transposed so that a frame is contiguous) before the band itself, so that
// a large band can be filled with w in one pass.
double medianSquaredDistance(const Eigen::MatrixXd& x, int m)
{
    std::vector<float> samples;
    samples.reserve(std::min<std::size_t>(kMedianSamples + std::size_t(x.rows()), std::size_t(x.rows()) * std::size_t(m) + 1));
    const Eigen::MatrixXd frames = x.transpose();
    forEachMedianSample(int(x.rows()), m, [&](int i, int o) {
        samples.push_back(float((frames.col(i) - frames.col(i + o)).squaredNorm()));
    });
    return medianOf(samples);
}

// The same median from a band already holding the squared distances.
double medianOfBandSamples(const BandedMatrix& band)
{
    std::vector<float> samples;
    samples.reserve(kMedianSamples + std::size_t(band.size()));
    forEachMedianSample(band.size(), band.bandwidth(), [&](int i, int o) { samples.push_back(band.upperRow(i)[o]); });
    return medianOf(samples);
}

} // namespace

std::vector<float> FrameSimilarity::neighbourSimilarity() const
{
    const int n = w.size();
    std::vector<float> out(std::size_t(std::max(n - 1, 0)), 0.0f);
    if (w.bandwidth() < 1)
        return out;
    for (int i = 0; i + 1 < n; ++i)
        out[std::size_t(i)] = w.upperRow(i)[1];
    return out;
}

FrameSimilarity FrameSimilarity::compute(const Eigen::MatrixXd& features, int maxOffset,
                                         const FrameSimilarityParams& params, const ProgressCallback& progress)
{
    if (maxOffset < 0)
        throw std::invalid_argument("FrameSimilarity: maxOffset must be >= 0, got " + std::to_string(maxOffset));
    if (params.bandwidth && !(*params.bandwidth > 0.0 && std::isfinite(*params.bandwidth)))
        throw std::invalid_argument("FrameSimilarity: bandwidth must be finite and > 0");
    if (!(params.bandwidthScale > 0.0 && std::isfinite(params.bandwidthScale)))
        throw std::invalid_argument("FrameSimilarity: bandwidthScale must be finite and > 0");
    if (params.localNeighbour < 1)
        throw std::invalid_argument("FrameSimilarity: localNeighbour must be >= 1");
    if (!features.allFinite())
        throw std::invalid_argument("FrameSimilarity: features contain NaN or infinity");

    const int n = int(features.rows());
    FrameSimilarity result;
    // Every entry is written below: the distances (or w) above the diagonal, then the diagonal.
    result.w = BandedMatrix(n, maxOffset, BandedMatrix::Fill::BandOnly);
    BandedMatrix& band = result.w;
    const int m = band.bandwidth();
    checkProgress(progress, 0.0);

    // A band that fits in cache is filled with squared distances first and the median read from
    // its entries (the same sample positions): no separate distance computations for the
    // samples, and the exp pass stays in cache (86_01 at 30 fps: w ~0.4 ms less). A larger band
    // takes the median first so that w goes straight into it in one pass. The local kernel
    // needs every distance before any w.
    const bool local = params.kernel == FrameSimilarityParams::Kernel::Local;
    const bool distancesFirst = local || band.memoryBytes() <= kCachedBandBytes;
    if (distancesFirst)
        squaredDistances(features, band, std::nullopt, progress);
    double h = 1.0;
    if (params.bandwidth) {
        h = *params.bandwidth;
    } else {
        const double median = distancesFirst ? medianOfBandSamples(band) : medianSquaredDistance(features, m);
        // All frames identical: any h gives w = 1; keep 1 to stay finite.
        h = median > 0.0 ? std::sqrt(median) * params.bandwidthScale : 1.0;
    }
    result.bandwidth = h;
    const double globalFactor = -1.0 / (2.0 * h * h);
    if (!distancesFirst) {
        squaredDistances(features, band, float(globalFactor), progress);
    } else if (!local) {
        for (int i = 0; i < n; ++i) {
            const int last = std::min(m, n - 1 - i);
            if (last < 1)
                continue;
            auto entries = Eigen::Map<Eigen::ArrayXf>(band.upperRow(i) + 1, last);
            toGaussian(entries, float(globalFactor));
        }
    }

    if (params.kernel == FrameSimilarityParams::Kernel::Local) {
        result.localScales.assign(std::size_t(n), h);
        std::vector<float> neighbours;
        for (int i = 0; i < n; ++i) {
            neighbours.clear();
            for (int o = 1; o <= std::min(m, i); ++o)
                neighbours.push_back(band.upperRow(i - o)[o]);
            const float* row = band.upperRow(i);
            for (int o = 1; o <= std::min(m, n - 1 - i); ++o)
                neighbours.push_back(row[o]);
            if (neighbours.empty())
                continue;
            const std::size_t kth = std::min<std::size_t>(std::size_t(params.localNeighbour), neighbours.size()) - 1;
            std::nth_element(neighbours.begin(), neighbours.begin() + std::ptrdiff_t(kth), neighbours.end());
            const double hi = std::sqrt(double(neighbours[kth])) * params.bandwidthScale;
            if (hi > 0.0)
                result.localScales[std::size_t(i)] = hi; // a zero scale keeps the global h
        }
        std::vector<double> sorted = result.localScales;
        if (!sorted.empty()) {
            std::nth_element(sorted.begin(), sorted.begin() + std::ptrdiff_t(sorted.size() / 2), sorted.end());
            result.bandwidth = sorted[sorted.size() / 2];
        }
    }

    for (int i = 0; i < n; ++i) {
        float* row = band.upperRow(i);
        row[0] = 1.0f;
        if (local) {
            const int last = std::min(m, n - 1 - i);
            const double hi = result.localScales[std::size_t(i)];
            for (int o = 1; o <= last; ++o)
                row[o] = float(std::exp(-double(row[o]) / (2.0 * hi * result.localScales[std::size_t(i + o)])));
            if ((i & 1023) == 1023)
                checkProgress(progress, 0.8 + 0.2 * double(i) / double(n));
        }
    }
    checkProgress(progress, 1.0);
    return result;
}

} // namespace motioncuts
