// SPDX-License-Identifier: MIT
#include "core/engine/parameter_suggestion.h"

#include "core/engine/segmentation_engine.h"
#include "core/segment/exact_ncut.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

namespace motioncuts {

namespace {

/// A pair of neighbouring segments counts as different behaviours when their mean
/// features are this many pooled within-segment standard deviations apart. Dimensionless,
/// so it does not depend on the frame rate or the clip; calibrated on splices of CMU
/// subjects other than 86 (see tests/core/engine and the README).
constexpr double kSeparationThreshold = 1.0;

/// Candidate sigmas, in seconds: from short gestures to long locomotion.
constexpr double kSigmaSeconds[] = {2.0, 3.0, 5.0, 8.0, 12.0};

/// Upper bound on the K searched: more behaviours than this in one take is not a take.
constexpr int kMaxK = 20;

/// Least separation between neighbouring segments of the cut list, in pooled standard
/// deviations: min over k of ||mean_k - mean_k+1|| / sqrt((var_k + var_k+1) / 2), where
/// var is the mean squared distance of a segment's frames to its mean.
double leastSeparation(const Eigen::MatrixXd& x, const std::vector<int>& cuts)
{
    std::vector<int> bounds{0};
    bounds.insert(bounds.end(), cuts.begin(), cuts.end());
    bounds.push_back(int(x.rows()));
    std::vector<Eigen::RowVectorXd> means;
    std::vector<double> variances;
    for (size_t s = 0; s + 1 < bounds.size(); ++s) {
        const auto block = x.middleRows(bounds[s], bounds[s + 1] - bounds[s]);
        const Eigen::RowVectorXd mean = block.colwise().mean();
        means.push_back(mean);
        variances.push_back((block.rowwise() - mean).rowwise().squaredNorm().mean());
    }
    double least = std::numeric_limits<double>::infinity();
    for (size_t s = 0; s + 1 < means.size(); ++s) {
        const double pooled = std::sqrt(std::max(1e-12, 0.5 * (variances[s] + variances[s + 1])));
        least = std::min(least, (means[s] - means[s + 1]).norm() / pooled);
    }
    return least;
}

struct KChoice {
    int k = 1;
    std::vector<int> cuts;
    std::vector<double> ncut;
    std::vector<double> separation;
};

KChoice chooseK(SegmentationEngine& engine, const SegmentationParams& params, const ProgressCallback& progress)
{
    const auto features = engine.features(params);
    const auto W = engine.graph(params);
    const int n = features->frameCount();
    const int minFrames = std::max(1, int(std::lround(params.minSegmentSeconds * features->fps)));
    const int maxK = std::max(1, std::min(kMaxK, n / minFrames));
    ExactNcutParams solver;
    solver.minSegmentFrames = minFrames;
    KChoice choice;
    for (int k = 1; k <= maxK; ++k) {
        if (!reportProgress(progress, double(k) / maxK))
            throw OperationCancelled{};
        const Segmentation s = ExactNcut::segment(*W, k, solver);
        choice.ncut.push_back(s.ncutValue);
        const double separation = k == 1 ? std::numeric_limits<double>::infinity() : leastSeparation(features->values, s.cuts);
        choice.separation.push_back(separation);
        if (separation >= kSeparationThreshold) {
            choice.k = k;
            choice.cuts = s.cuts;
        }
    }
    return choice;
}

/// Agreement of two cut lists: the fraction of cuts with a partner within `tolerance` frames.
double agreement(const std::vector<int>& a, const std::vector<int>& b, int tolerance)
{
    if (a.empty() && b.empty())
        return 1.0;
    auto matched = [tolerance](const std::vector<int>& from, const std::vector<int>& to) {
        int count = 0;
        for (int c : from)
            for (int d : to)
                if (std::abs(c - d) <= tolerance) {
                    ++count;
                    break;
                }
        return count;
    };
    return double(matched(a, b) + matched(b, a)) / double(a.size() + b.size());
}

} // namespace

ParameterSuggestion suggestParameters(SegmentationEngine& engine, const SegmentationParams& params,
                                      const ProgressCallback& progress)
{
    const auto features = engine.features(params);
    const double fps = features->fps;
    ParameterSuggestion suggestion;

    std::vector<double> sigmas;
    if (params.autoSigma) {
        const double duration = features->frameCount() / fps;
        for (double s : kSigmaSeconds)
            if (s <= std::max(kSigmaSeconds[0], duration / 2.0))
                sigmas.push_back(s * fps);
    } else {
        sigmas.push_back(params.sigmaFrames);
    }

    std::vector<KChoice> choices;
    for (size_t i = 0; i < sigmas.size(); ++i) {
        SegmentationParams p = params;
        p.sigmaFrames = sigmas[i];
        const double from = double(i) / sigmas.size(), to = double(i + 1) / sigmas.size();
        if (params.autoK) {
            choices.push_back(chooseK(engine, p, [&](double f) { return reportProgress(progress, from + (to - from) * f); }));
        } else {
            KChoice fixed;
            fixed.k = params.k;
            const auto W = engine.graph(p);
            ExactNcutParams solver;
            solver.minSegmentFrames = std::max(1, int(std::lround(params.minSegmentSeconds * fps)));
            fixed.cuts = ExactNcut::segment(*W, params.k, solver).cuts;
            choices.push_back(fixed);
        }
    }

    // The most stable sigma: its cuts agree best with those of its neighbouring candidates.
    size_t best = 0;
    double bestScore = -1.0;
    const int tolerance = int(std::lround(fps)); // 1 s
    for (size_t i = 0; i < choices.size(); ++i) {
        double score = 0.0;
        int neighbours = 0;
        for (size_t j : {i - 1, i + 1})
            if (j < choices.size()) {
                score += agreement(choices[i].cuts, choices[j].cuts, tolerance);
                ++neighbours;
            }
        score = neighbours ? score / neighbours : 1.0;
        if (score > bestScore + 1e-9) {
            bestScore = score;
            best = i;
        }
    }
    suggestion.sigmaFrames = sigmas[best];
    suggestion.k = choices[best].k;
    suggestion.ncutPerK = choices[best].ncut;
    suggestion.separationPerK = choices[best].separation;
    std::ostringstream why;
    why << "sigma " << sigmas[best] / fps << " s (stability " << bestScore << "), K " << suggestion.k
        << " (largest K whose neighbouring segments are >= " << kSeparationThreshold << " pooled SD apart)";
    suggestion.rationale = why.str();
    return suggestion;
}

} // namespace motioncuts
