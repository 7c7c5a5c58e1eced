// SPDX-License-Identifier: MIT
#include "core/segment/pca_segmenter.h"
#include "core/segment/baseline_support.h"

#include <Eigen/SVD>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

using baseline::allRowsEqual;
using baseline::energyRank;
using baseline::framesFromSeconds;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

} // namespace

Segmentation PcaSegmenter::segment(const Eigen::MatrixXd& X, double fps, const PcaSegmenterParams& params,
                                   const ProgressCallback& progress)
{
    return segmentDetailed(X, fps, params, progress).segmentation;
}

PcaSegmenterDetails PcaSegmenter::segmentDetailed(const Eigen::MatrixXd& X, double fps,
                                                  const PcaSegmenterParams& params, const ProgressCallback& progress)
{
    baseline::requireValidInput(X, fps, "PcaSegmenter");
    if (!(params.windowSeconds > 0.0) || !(params.derivativeLagSeconds > 0.0) || !(params.energy > 0.0)
        || !(params.energy <= 1.0) || !(params.thresholdSigmas >= 0.0) || !std::isfinite(params.windowSeconds)
        || !std::isfinite(params.derivativeLagSeconds) || !std::isfinite(params.thresholdSigmas))
        throw std::invalid_argument("PcaSegmenter: parameters out of range");

    const int n = int(X.rows());
    const int k = framesFromSeconds(params.windowSeconds, fps, 2);
    const int l = framesFromSeconds(params.derivativeLagSeconds, fps, 1);
    const int warmup = std::max(k, 2);

    PcaSegmenterDetails details;
    Segmentation& result = details.segmentation;
    result.ncutValue = kNaN;
    details.derivative.assign(size_t(n), kNaN);

    if (allRowsEqual(X)) {
        result.status = SegmentationStatus::Degenerate;
        result.labels = {0};
        result.warnings.push_back("PCA: all frames are identical; no cuts");
        return details;
    }
    // The first possible cut is at s + k - 1 + l + warmup.
    if (n < k + l + warmup) {
        result.labels = {0};
        result.warnings.push_back("PCA: " + std::to_string(n) + " frames are too few for a " + std::to_string(k)
                                  + "-frame model window and a " + std::to_string(l) + "-frame lag; no cuts");
        return details;
    }

    // A d that exceeds the threshold only by rounding must not cut (e.g. noise-free data
    // lying exactly in the subspace gives d == 0 and std == 0).
    const Eigen::RowVectorXd globalMean = X.colwise().mean();
    const double perFrameVariance = (X.rowwise() - globalMean).squaredNorm() / n;
    const double slack = 1e-9 * perFrameVariance * l;

    std::vector<double> cumulative; // cumulative[j - s + 1] = sum of errors of frames s..j
    int start = 0;
    while (start + k + l + warmup <= n) {
        details.modelStarts.push_back(start);
        const auto window = X.middleRows(start, k);
        const Eigen::RowVectorXd centre = window.colwise().mean();
        const Eigen::MatrixXd centred = window.rowwise() - centre;
        Eigen::BDCSVD<Eigen::MatrixXd> svd(centred, Eigen::ComputeThinV);
        const int r = energyRank(svd.singularValues().array().square().matrix(), params.energy);
        details.dimensions.push_back(r);
        const Eigen::MatrixXd basis = svd.matrixV().leftCols(r); // D x r, orthonormal columns

        cumulative.assign(1, 0.0);
        double mean = 0.0, m2 = 0.0; // Welford statistics of the d values since `start`
        int count = 0;
        int cut = -1;
        for (int i = start; i < n; ++i) {
            const Eigen::RowVectorXd y = X.row(i) - centre;
            const double error = std::max(0.0, y.squaredNorm() - (y * basis).squaredNorm());
            cumulative.push_back(cumulative.back() + error);
            if (i >= start + k - 1 + l) {
                const double d = cumulative[size_t(i - start + 1)] - cumulative[size_t(i - start + 1 - l)];
                details.derivative[size_t(i)] = d;
                if (count >= warmup) {
                    const double stdDev = std::sqrt(m2 / count);
                    if (d > mean + params.thresholdSigmas * stdDev + slack) {
                        cut = i;
                        break;
                    }
                }
                ++count;
                const double delta = d - mean;
                mean += delta / count;
                m2 += delta * (d - mean);
            }
            if ((i & 255) == 0 && !reportProgress(progress, double(i) / n)) {
                PcaSegmenterDetails cancelled;
                cancelled.segmentation.status = SegmentationStatus::Cancelled;
                cancelled.segmentation.ncutValue = kNaN;
                return cancelled;
            }
        }
        if (cut < 0)
            break;
        result.cuts.push_back(cut);
        start = cut;
    }
    // Online segmenters do not cluster: every segment is its own behaviour.
    for (size_t s = 0; s <= result.cuts.size(); ++s)
        result.labels.push_back(int(s));
    reportProgress(progress, 1.0);
    return details;
}

} // namespace motioncuts
