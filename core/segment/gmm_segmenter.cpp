// SPDX-License-Identifier: MIT
#include "core/segment/gmm_segmenter.h"
#include "core/segment/baseline_support.h"

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <random>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

using baseline::allRowsEqual;
using baseline::energyRank;
using baseline::framesFromSeconds;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/// mt19937_64's output sequence is fixed by the standard, unlike std's distributions, so
/// this keeps results identical across standard libraries.
double uniform01(std::mt19937_64& generator) { return double(generator() >> 11) * 0x1.0p-53; }

struct Run {
    int start = 0;
    int length = 0;
    int label = 0;
};

std::vector<Run> runsOf(const std::vector<int>& frameLabels)
{
    std::vector<Run> runs;
    for (int i = 0; i < int(frameLabels.size()); ++i) {
        if (runs.empty() || runs.back().label != frameLabels[size_t(i)])
            runs.push_back({i, 0, frameLabels[size_t(i)]});
        ++runs.back().length;
    }
    return runs;
}

/// Relabels runs shorter than minFrames with their longer neighbour's component, shortest
/// first, until none is left (or a single run remains).
void mergeShortRuns(std::vector<Run>& runs, int minFrames)
{
    while (runs.size() > 1) {
        size_t shortest = 0;
        for (size_t i = 1; i < runs.size(); ++i)
            if (runs[i].length < runs[shortest].length)
                shortest = i;
        if (runs[shortest].length >= minFrames)
            return;
        size_t into;
        if (shortest == 0)
            into = 1;
        else if (shortest + 1 == runs.size())
            into = shortest - 1;
        else
            into = runs[shortest - 1].length >= runs[shortest + 1].length ? shortest - 1 : shortest + 1;
        runs[shortest].label = runs[into].label;
        std::vector<Run> merged;
        for (const Run& run : runs) {
            if (!merged.empty() && merged.back().label == run.label)
                merged.back().length += run.length;
            else
                merged.push_back(run);
        }
        runs = std::move(merged);
    }
}

struct Mixture {
    Eigen::VectorXd logWeights;
    std::vector<Eigen::RowVectorXd> means;
    std::vector<Eigen::MatrixXd> lowerCholesky; // of each covariance
    std::vector<double> logDeterminants;
};

} // namespace

Segmentation GmmSegmenter::segment(const Eigen::MatrixXd& X, double fps, int k, const GmmSegmenterParams& params,
                                   const ProgressCallback& progress)
{
    return segmentDetailed(X, fps, k, params, progress).segmentation;
}

GmmSegmenterDetails GmmSegmenter::segmentDetailed(const Eigen::MatrixXd& X, double fps, int k,
                                                  const GmmSegmenterParams& params, const ProgressCallback& progress)
{
    baseline::requireValidInput(X, fps, "GmmSegmenter");
    const int n = int(X.rows());
    if (k < 1 || k > n)
        throw std::invalid_argument("GmmSegmenter: k must be in [1, frames], got " + std::to_string(k));
    const int components = params.components > 0 ? params.components : k;
    if (params.components < 0 || components > n)
        throw std::invalid_argument("GmmSegmenter: components must be in [1, frames], got "
                                    + std::to_string(params.components));
    if (!(params.energy > 0.0) || !(params.energy <= 1.0) || params.maxIterations < 1 || !(params.tolerance >= 0.0)
        || !(params.minSegmentSeconds >= 0.0) || !std::isfinite(params.minSegmentSeconds))
        throw std::invalid_argument("GmmSegmenter: parameters out of range");

    GmmSegmenterDetails details;
    Segmentation& result = details.segmentation;
    result.ncutValue = kNaN;
    if (allRowsEqual(X)) {
        result.status = SegmentationStatus::Degenerate;
        result.labels = {0};
        details.frameLabels.assign(size_t(n), 0);
        result.warnings.push_back("GMM: all frames are identical; no cuts");
        return details;
    }

    // PCA over the whole clip, through the D x D covariance (N is much larger than D).
    const Eigen::RowVectorXd centre = X.colwise().mean();
    const Eigen::MatrixXd centred = X.rowwise() - centre;
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> pca((centred.transpose() * centred) / double(n));
    const Eigen::VectorXd lambda = pca.eigenvalues().reverse().cwiseMax(0.0);
    const int r = std::max(1, energyRank(lambda, params.energy));
    details.reducedDimension = r;
    const Eigen::MatrixXd z = centred * pca.eigenvectors().rowwise().reverse().leftCols(r); // N x r
    const double psi = 1e-3 * std::max(lambda.head(r).sum() / r, std::numeric_limits<double>::min());

    // k-means++ seeding, then one hard assignment to the nearest seed.
    std::mt19937_64 generator(params.seed);
    std::vector<int> seeds;
    Eigen::VectorXd nearest = Eigen::VectorXd::Constant(n, std::numeric_limits<double>::infinity());
    seeds.push_back(std::min(n - 1, int(uniform01(generator) * n)));
    while (int(seeds.size()) < components) {
        nearest = nearest.cwiseMin((z.rowwise() - z.row(seeds.back())).rowwise().squaredNorm());
        const double total = nearest.sum();
        int chosen = std::min(n - 1, int(uniform01(generator) * n)); // all points coincide with seeds
        if (total > 0.0) {
            const double target = uniform01(generator) * total;
            double accumulated = 0.0;
            chosen = n - 1;
            for (int i = 0; i < n; ++i) {
                accumulated += nearest[i];
                if (accumulated > target && nearest[i] > 0.0) {
                    chosen = i;
                    break;
                }
            }
        }
        seeds.push_back(chosen);
    }
    Eigen::MatrixXd responsibility = Eigen::MatrixXd::Zero(n, components);
    for (int i = 0; i < n; ++i) {
        int best = 0;
        double bestDistance = std::numeric_limits<double>::infinity();
        for (int c = 0; c < components; ++c) {
            const double distance = (z.row(i) - z.row(seeds[size_t(c)])).squaredNorm();
            if (distance < bestDistance) {
                bestDistance = distance;
                best = c;
            }
        }
        responsibility(i, best) = 1.0;
    }

    Mixture mixture;
    mixture.logWeights.resize(components);
    mixture.means.resize(size_t(components));
    mixture.lowerCholesky.resize(size_t(components));
    mixture.logDeterminants.resize(size_t(components));
    for (int c = 0; c < components; ++c)
        mixture.means[size_t(c)] = z.row(seeds[size_t(c)]);
    const Eigen::MatrixXd identity = Eigen::MatrixXd::Identity(r, r);

    // MAP M-step (see the header): the ridge keeps every covariance positive definite even
    // for a component that owns a handful of identical frames.
    auto maximise = [&]() {
        for (int c = 0; c < components; ++c) {
            const double weight = responsibility.col(c).sum();
            if (weight > 1e-12)
                mixture.means[size_t(c)] = (responsibility.col(c).transpose() * z) / weight;
            const Eigen::MatrixXd y = z.rowwise() - mixture.means[size_t(c)];
            const Eigen::MatrixXd weighted = y.array().colwise() * responsibility.col(c).array();
            const Eigen::MatrixXd covariance = (weighted.transpose() * y + psi * identity) / (weight + 1.0);
            Eigen::LLT<Eigen::MatrixXd> llt(covariance);
            mixture.lowerCholesky[size_t(c)] = llt.matrixL();
            mixture.logDeterminants[size_t(c)] =
                2.0 * mixture.lowerCholesky[size_t(c)].diagonal().array().log().sum();
            mixture.logWeights[c] = std::log((weight + 1.0) / double(n + components));
        }
    };

    Eigen::MatrixXd logDensity(n, components);
    const double logTwoPi = std::log(2.0 * std::numbers::pi);
    // E-step: responsibilities by log-sum-exp; returns the data log-likelihood.
    auto expect = [&]() {
        for (int c = 0; c < components; ++c) {
            const Eigen::MatrixXd y = (z.rowwise() - mixture.means[size_t(c)]).transpose(); // r x N
            const Eigen::MatrixXd whitened =
                mixture.lowerCholesky[size_t(c)].triangularView<Eigen::Lower>().solve(y);
            logDensity.col(c) = (mixture.logWeights[c]
                                 - 0.5 * (r * logTwoPi + mixture.logDeterminants[size_t(c)]))
                                - 0.5 * whitened.colwise().squaredNorm().transpose().array();
        }
        double logLikelihood = 0.0;
        for (int i = 0; i < n; ++i) {
            const double top = logDensity.row(i).maxCoeff();
            const Eigen::ArrayXd shifted = (logDensity.row(i).array() - top).exp().transpose();
            const double total = shifted.sum();
            logLikelihood += top + std::log(total);
            responsibility.row(i) = (shifted / total).transpose().matrix();
        }
        return logLikelihood;
    };
    auto logPrior = [&]() {
        double prior = 0.0;
        for (int c = 0; c < components; ++c) {
            const Eigen::MatrixXd inverseL =
                mixture.lowerCholesky[size_t(c)].triangularView<Eigen::Lower>().solve(identity);
            // tr(Sigma^-1) = ||L^-1||_F^2
            prior += mixture.logWeights[c] - 0.5 * mixture.logDeterminants[size_t(c)]
                     - 0.5 * psi * inverseL.squaredNorm();
        }
        return prior;
    };

    maximise();
    bool converged = false;
    for (int iteration = 0; iteration < params.maxIterations; ++iteration) {
        const double logLikelihood = expect();
        const double objective = logLikelihood + logPrior();
        details.logLikelihood.push_back(logLikelihood);
        details.objective.push_back(objective);
        details.iterations = iteration + 1;
        if (iteration > 0
            && std::abs(objective - details.objective[size_t(iteration - 1)]) <= params.tolerance * std::abs(objective)) {
            converged = true;
            break;
        }
        if (!reportProgress(progress, double(iteration + 1) / params.maxIterations)) {
            GmmSegmenterDetails cancelled;
            cancelled.segmentation.status = SegmentationStatus::Cancelled;
            cancelled.segmentation.ncutValue = kNaN;
            return cancelled;
        }
        if (iteration + 1 < params.maxIterations)
            maximise();
    }
    if (!converged) {
        result.status = SegmentationStatus::NotConverged;
        result.warnings.push_back("GMM: EM did not converge in " + std::to_string(params.maxIterations)
                                  + " iterations");
    }

    details.frameLabels.resize(size_t(n));
    for (int i = 0; i < n; ++i) {
        Eigen::Index best = 0;
        logDensity.row(i).maxCoeff(&best);
        details.frameLabels[size_t(i)] = int(best);
    }
    std::vector<Run> runs = runsOf(details.frameLabels);
    const int minFrames = int(std::lround(params.minSegmentSeconds * fps));
    if (minFrames > 1)
        mergeShortRuns(runs, minFrames);
    for (size_t s = 0; s < runs.size(); ++s) {
        if (s > 0)
            result.cuts.push_back(runs[s].start);
        result.labels.push_back(runs[s].label);
    }
    reportProgress(progress, 1.0);
    return details;
}

} // namespace motioncuts
