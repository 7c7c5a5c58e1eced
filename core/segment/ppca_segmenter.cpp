// SPDX-License-Identifier: MIT
#include "core/segment/ppca_segmenter.h"
#include "core/segment/baseline_support.h"

#include <Eigen/Eigenvalues>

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

Segmentation PpcaSegmenter::segment(const Eigen::MatrixXd& X, double fps, const PpcaSegmenterParams& params,
                                    const ProgressCallback& progress)
{
    return segmentDetailed(X, fps, params, progress).segmentation;
}

PpcaSegmenterDetails PpcaSegmenter::segmentDetailed(const Eigen::MatrixXd& X, double fps,
                                                    const PpcaSegmenterParams& params, const ProgressCallback& progress)
{
    baseline::requireValidInput(X, fps, "PpcaSegmenter");
    if (!(params.windowSeconds > 0.0) || !(params.stepSeconds > 0.0) || !(params.energy > 0.0)
        || !(params.energy <= 1.0) || !std::isfinite(params.threshold) || !std::isfinite(params.windowSeconds)
        || !std::isfinite(params.stepSeconds))
        throw std::invalid_argument("PpcaSegmenter: parameters out of range");

    const int n = int(X.rows());
    const int d = int(X.cols());
    const int t = framesFromSeconds(params.windowSeconds, fps, 2);
    const int step = framesFromSeconds(params.stepSeconds, fps, 1);

    PpcaSegmenterDetails details;
    Segmentation& result = details.segmentation;
    result.ncutValue = kNaN;

    if (allRowsEqual(X)) {
        result.status = SegmentationStatus::Degenerate;
        result.labels = {0};
        result.warnings.push_back("PPCA: all frames are identical; no cuts");
        return details;
    }
    if (n < 2 * t) {
        result.labels = {0};
        result.warnings.push_back("PPCA: " + std::to_string(n) + " frames are too few for a " + std::to_string(t)
                                  + "-frame model and look-ahead window; no cuts");
        return details;
    }

    // s2 must stay positive even for a window with no spread (a held pose), or every
    // later frame would be infinitely far; the floor is tiny against the clip's variance.
    const Eigen::RowVectorXd globalMean = X.colwise().mean();
    const double perDimVariance = (X.rowwise() - globalMean).squaredNorm() / (double(n) * d);
    const double varianceFloor = std::max(1e-12 * perDimVariance, std::numeric_limits<double>::min());

    Eigen::VectorXd sum(d);
    Eigen::MatrixXd scatter(d, d);
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eigen(d);
    int start = 0;
    long evaluations = 0;
    const long expectedEvaluations = std::max(1, (n - 2 * t) / step + 1);
    while (start + 2 * t <= n) {
        details.modelStarts.push_back(start);
        // Sums are taken relative to the first modelled frame so the covariance does not
        // suffer from cancellation when the features sit far from the origin.
        const Eigen::RowVectorXd reference = X.row(start);
        sum.setZero();
        scatter.setZero();
        int modelled = 0;
        auto addFrames = [&](int until) {
            for (; start + modelled < until; ++modelled) {
                const Eigen::VectorXd y = (X.row(start + modelled) - reference).transpose();
                sum += y;
                scatter.selfadjointView<Eigen::Lower>().rankUpdate(y);
            }
        };

        double previous = -std::numeric_limits<double>::infinity();
        double beforePrevious = -std::numeric_limits<double>::infinity();
        int previousEnd = -1;
        int cut = -1;
        for (int end = start + t; end + t <= n; end += step) {
            addFrames(end);
            const Eigen::VectorXd offset = sum / modelled;
            Eigen::MatrixXd covariance = scatter.selfadjointView<Eigen::Lower>();
            covariance -= double(modelled) * offset * offset.transpose();
            covariance /= double(modelled - 1);
            eigen.compute(covariance);
            // Eigen sorts ascending; the model wants the leading directions first.
            const Eigen::VectorXd lambda = eigen.eigenvalues().reverse().cwiseMax(0.0);
            const Eigen::MatrixXd vectors = eigen.eigenvectors().rowwise().reverse();
            const int r = energyRank(lambda, params.energy);
            double s2 = r < d ? lambda.tail(d - r).sum() / double(d - r) : 0.0;
            s2 = std::max(s2, varianceFloor);

            const Eigen::RowVectorXd mean = reference + offset.transpose();
            const Eigen::MatrixXd ahead = X.middleRows(end, t).rowwise() - mean;
            const Eigen::MatrixXd projected = ahead * vectors.leftCols(r); // t x r
            const Eigen::ArrayXd inverseLambda = lambda.head(r).cwiseMax(s2).cwiseInverse().array();
            double h = 0.0;
            for (int i = 0; i < t; ++i) {
                const double inPlane = (projected.row(i).array().square() * inverseLambda.transpose()).sum();
                const double residual = std::max(0.0, ahead.row(i).squaredNorm() - projected.row(i).squaredNorm());
                h += inPlane + (r < d ? residual / s2 : 0.0);
            }
            h /= t;
            details.modelEnds.push_back(end);
            details.distances.push_back(h);

            // A peak above R: the previous sample rose above R and this one falls.
            if (previous > params.threshold && previous >= beforePrevious && h < previous) {
                cut = previousEnd;
                break;
            }
            beforePrevious = previous;
            previous = h;
            previousEnd = end;
            if (!reportProgress(progress, std::min(1.0, double(++evaluations) / double(expectedEvaluations)))) {
                PpcaSegmenterDetails cancelled;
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
    for (size_t s = 0; s <= result.cuts.size(); ++s)
        result.labels.push_back(int(s));
    reportProgress(progress, 1.0);
    return details;
}

} // namespace motioncuts
