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

/// Per-segment means and mean squared distances to them.
struct SegmentStats {
    std::vector<Eigen::RowVectorXd> means;
    std::vector<double> variances;
    double withinSum = 0.0; ///< sum over frames of squared distance to their segment's mean
};

SegmentStats segmentStats(const Eigen::MatrixXd& x, const std::vector<int>& cuts)
{
    std::vector<int> bounds{0};
    bounds.insert(bounds.end(), cuts.begin(), cuts.end());
    bounds.push_back(int(x.rows()));
    SegmentStats stats;
    for (size_t s = 0; s + 1 < bounds.size(); ++s) {
        const auto block = x.middleRows(bounds[s], bounds[s + 1] - bounds[s]);
        const Eigen::RowVectorXd mean = block.colwise().mean();
        const double sum = (block.rowwise() - mean).rowwise().squaredNorm().sum();
        stats.means.push_back(mean);
        stats.variances.push_back(sum / double(block.rows()));
        stats.withinSum += sum;
    }
    return stats;
}

/// Least separation between neighbouring segments, in pooled standard deviations:
/// min over k of ||mean_k - mean_k+1|| / sqrt((var_k + var_k+1) / 2).
double leastSeparation(const SegmentStats& stats)
{
    double least = std::numeric_limits<double>::infinity();
    for (size_t s = 0; s + 1 < stats.means.size(); ++s) {
        const double pooled = std::sqrt(std::max(1e-12, 0.5 * (stats.variances[s] + stats.variances[s + 1])));
        least = std::min(least, (stats.means[s] - stats.means[s + 1]).norm() / pooled);
    }
    return least;
}

struct KChoice {
    int k = 1;
    std::vector<int> cuts;
    std::vector<double> ncut;
    std::vector<double> separation;
    std::vector<double> unexplained;
};

KChoice chooseK(SegmentationEngine& engine, const SegmentationParams& params, const SuggestionOptions& options,
                const ProgressCallback& progress)
{
    const auto features = engine.features(params);
    const auto W = engine.graph(params);
    const int n = features->frameCount();
    const int minFrames = std::max(1, int(std::lround(params.minSegmentSeconds * features->fps)));
    const int maxK = std::max(1, std::min(options.maxK, n / minFrames));
    ExactNcutParams solver;
    solver.minSegmentFrames = minFrames;
    const ExactNcutSolution solution = ExactNcut::solve(*W, maxK, solver, progress);
    if (solution.segmentation.status == SegmentationStatus::Cancelled)
        throw OperationCancelled{};

    KChoice choice;
    double total = 0.0;
    double bestScore = std::numeric_limits<double>::infinity();
    for (int k = 1; k <= maxK; ++k) {
        const double ncut = solution.optimalNcutPerK[size_t(k - 1)];
        choice.ncut.push_back(ncut);
        if (!std::isfinite(ncut)) {
            choice.separation.push_back(0.0);
            choice.unexplained.push_back(1.0);
            continue;
        }
        const std::vector<int>& cuts = solution.cutsPerK[size_t(k - 1)];
        const SegmentStats stats = segmentStats(features->values, cuts);
        if (k == 1)
            total = std::max(1e-300, stats.withinSum);
        const double separation = k == 1 ? std::numeric_limits<double>::infinity() : leastSeparation(stats);
        const double unexplained = stats.withinSum / total;
        choice.separation.push_back(separation);
        choice.unexplained.push_back(unexplained);
        bool take = false;
        switch (options.kRule) {
        case KRule::Separation:
            take = separation >= options.kThreshold;
            break;
        case KRule::Penalised: {
            const double score = unexplained + options.kThreshold * (k - 1);
            take = score < bestScore - 1e-12;
            if (take)
                bestScore = score;
            break;
        }
        }
        if (take) {
            choice.k = k;
            choice.cuts = cuts;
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

const char* ruleText(KRule rule)
{
    switch (rule) {
    case KRule::Separation:
        return "largest K whose neighbouring segments are >= this many pooled SD apart";
    case KRule::Penalised:
        return "min unexplained variance + this per extra segment";
    }
    return "?";
}

} // namespace

ParameterSuggestion suggestParameters(SegmentationEngine& engine, const SegmentationParams& params,
                                      const ProgressCallback& progress, const SuggestionOptions& options)
{
    const auto features = engine.features(params);
    const double fps = features->fps;
    ParameterSuggestion suggestion;

    std::vector<double> sigmas;
    if (params.autoSigma) {
        if (options.sigmaSeconds.empty())
            throw std::invalid_argument("automatic sigma needs at least one candidate");
        const double duration = features->frameCount() / fps;
        for (double s : options.sigmaSeconds)
            if (s <= std::max(options.sigmaSeconds.front(), duration / 2.0))
                sigmas.push_back(s * fps);
    } else {
        sigmas.push_back(params.sigmaFrames);
    }

    std::vector<KChoice> choices;
    for (size_t i = 0; i < sigmas.size(); ++i) {
        SegmentationParams p = params;
        p.sigmaFrames = sigmas[i];
        const double from = double(i) / sigmas.size(), to = double(i + 1) / sigmas.size();
        const ProgressCallback part = [&](double f) { return reportProgress(progress, from + (to - from) * f); };
        if (params.autoK) {
            choices.push_back(chooseK(engine, p, options, part));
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
    suggestion.unexplainedPerK = choices[best].unexplained;
    std::ostringstream why;
    why << "sigma " << sigmas[best] / fps << " s";
    if (sigmas.size() > 1)
        why << " (stability " << bestScore << ")";
    why << ", K " << suggestion.k;
    if (params.autoK)
        why << " (" << ruleText(options.kRule) << ": " << options.kThreshold << ")";
    suggestion.rationale = why.str();
    return suggestion;
}

} // namespace motioncuts
