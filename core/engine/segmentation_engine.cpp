// SPDX-License-Identifier: MIT
#include "core/engine/segmentation_engine.h"

#include "core/engine/parameter_suggestion.h"
#include "core/features/feature_extractor.h"
#include "core/graph/frame_similarity.h"
#include "core/graph/motion_similarity_graph.h"
#include "core/segment/exact_ncut.h"
#include "core/segment/gmm_segmenter.h"
#include "core/segment/ncut_value.h"
#include "core/segment/pca_segmenter.h"
#include "core/segment/ppca_segmenter.h"
#include "core/segment/spectral_ncut.h"

#include <chrono>
#include <cmath>
#include <map>
#include <stdexcept>
#include <string>
#include <tuple>

namespace motioncuts {

namespace {

/// Entries of t = exp(-|i-j|/sigma) below this are dropped from W (see MotionSimilarityGraph).
constexpr double kTemporalTolerance = 1e-4;

/// Identifies a feature matrix: the set, the working rate and the summary window.
using FeatureKey = std::tuple<FeatureSet, double, double>;

/// Scales one progress callback onto the sub-range [from, to].
ProgressCallback subRange(const ProgressCallback& progress, double from, double to)
{
    if (!progress)
        return {};
    return [progress, from, to](double f) { return progress(from + (to - from) * f); };
}

FeatureOptions featureOptionsFor(const SegmentationParams& params)
{
    const FeatureSet set = params.featureSet;
    FeatureOptions options;
    options.workingFps = params.workingFps;
    options.windowSeconds = params.featureWindowSeconds;
    // The rich sets carry a few hundred correlated columns; their leading principal axes
    // keep the frame distances (and so w) almost unchanged at a fraction of the cost.
    if (set == FeatureSet::Windowed || set == FeatureSet::JointAngles) {
        options.reducedEnergy = 0.99;
        options.maxReducedDimension = 48;
    }
    return options;
}

FeatureKey featureKey(const SegmentationParams& params)
{
    // The window only shapes the windowed set; keep one cache entry for the others.
    const double window = params.featureSet == FeatureSet::Windowed ? params.featureWindowSeconds : 0.0;
    return {params.featureSet, params.workingFps, window};
}

void validate(const SegmentationParams& params)
{
    if (!(params.workingFps > 0.0) || !std::isfinite(params.workingFps))
        throw std::invalid_argument("working frame rate must be a positive number, got " + std::to_string(params.workingFps));
    if (!params.autoSigma && (!(params.sigmaFrames > 0.0) || !std::isfinite(params.sigmaFrames)))
        throw std::invalid_argument("sigma must be a positive number of frames, got " + std::to_string(params.sigmaFrames));
    if (!params.autoK && params.k < 1)
        throw std::invalid_argument("K must be at least 1, got " + std::to_string(params.k));
    if (!(params.featureWindowSeconds > 0.0) || !std::isfinite(params.featureWindowSeconds))
        throw std::invalid_argument("feature window must be a positive number of seconds");
    if (!(params.minSegmentSeconds >= 0.0))
        throw std::invalid_argument("minimum segment duration must be >= 0 s");
}

} // namespace

struct SegmentationEngine::Cache {
    std::map<FeatureKey, std::shared_ptr<const FeatureMatrix>> features;
    std::map<FeatureKey, std::shared_ptr<const FrameSimilarity>> similarity;
    std::map<std::pair<FeatureKey, double>, std::shared_ptr<const BandedMatrix>> graphs;
};

SegmentationEngine::SegmentationEngine(std::shared_ptr<const Clip> clip)
    : m_clip(std::move(clip))
    , m_cache(std::make_unique<Cache>())
{
    if (!m_clip)
        throw std::invalid_argument("SegmentationEngine needs a clip");
}

SegmentationEngine::~SegmentationEngine() = default;

std::shared_ptr<const FeatureMatrix> SegmentationEngine::features(const SegmentationParams& params,
                                                                  const ProgressCallback& progress)
{
    std::lock_guard lock(m_mutex);
    const FeatureKey key = featureKey(params);
    auto& slot = m_cache->features[key];
    if (!slot)
        slot = std::make_shared<const FeatureMatrix>(FeatureExtractor::extract(
            *m_clip, params.featureSet, featureOptionsFor(params), progress));
    return slot;
}

std::shared_ptr<const BandedMatrix> SegmentationEngine::graph(const SegmentationParams& params,
                                                              const ProgressCallback& progress)
{
    std::lock_guard lock(m_mutex);
    const auto key = std::make_pair(featureKey(params), params.sigmaFrames);
    if (auto found = m_cache->graphs.find(key); found != m_cache->graphs.end())
        return found->second;

    const auto featureMatrix = features(params, subRange(progress, 0.0, 0.4));
    const int n = featureMatrix->frameCount();
    const int band = MotionSimilarityGraph::bandFor(params.sigmaFrames, kTemporalTolerance, n);
    auto& similarity = m_cache->similarity[featureKey(params)];
    if (!similarity || similarity->maxOffset() < band) {
        // Grow generously: dragging sigma upwards should not recompute w at every step.
        const int offset = std::min(std::max(n - 1, 0), std::max(band, similarity ? 2 * similarity->maxOffset() : band));
        similarity = std::make_shared<const FrameSimilarity>(
            FrameSimilarity::compute(featureMatrix->values, offset, {}, subRange(progress, 0.4, 0.9)));
    }
    auto graph = std::make_shared<const BandedMatrix>(
        MotionSimilarityGraph::build(*similarity, params.sigmaFrames, kTemporalTolerance));
    // Keep only a handful of graphs: each may be tens of MB.
    if (m_cache->graphs.size() >= 4)
        m_cache->graphs.erase(m_cache->graphs.begin());
    m_cache->graphs.emplace(key, graph);
    return graph;
}

std::vector<float> SegmentationEngine::neighbourSimilarity(const SegmentationParams& params)
{
    std::lock_guard lock(m_mutex);
    SegmentationParams p = params;
    if (!(p.sigmaFrames > 0.0))
        p.sigmaFrames = 1.0;
    graph(p); // makes sure the frame similarity exists
    return m_cache->similarity[featureKey(params)]->neighbourSimilarity();
}

std::vector<int> SegmentationEngine::workingFrameNumbers(const SegmentationParams& params)
{
    const auto f = features(params);
    std::vector<int> numbers;
    numbers.reserve(f->sourceRows.size());
    for (int row : f->sourceRows)
        numbers.push_back(m_clip->motion.frameNumber(row));
    return numbers;
}

SegmentationResult SegmentationEngine::run(const SegmentationParams& requested, const ProgressCallback& progress)
{
    validate(requested);
    const auto started = std::chrono::steady_clock::now();
    std::lock_guard lock(m_mutex);
    SegmentationResult result;
    result.params = requested;
    try {
        const auto featureMatrix = features(requested, subRange(progress, 0.0, 0.3));
        const int n = featureMatrix->frameCount();
        SegmentationParams& params = result.params;

        if (params.autoSigma || params.autoK) {
            const ParameterSuggestion suggestion =
                suggestParameters(*this, params, subRange(progress, 0.3, 0.7));
            if (params.autoSigma)
                params.sigmaFrames = suggestion.sigmaFrames;
            if (params.autoK)
                params.k = suggestion.k;
        }
        if (params.k > n)
            throw std::invalid_argument("K = " + std::to_string(params.k) + " is more than the clip's "
                                        + std::to_string(n) + " working frames");
        const int minSegmentFrames = std::max(1, int(std::lround(params.minSegmentSeconds * featureMatrix->fps)));
        if (int64_t(params.k) * minSegmentFrames > n)
            throw std::invalid_argument("K = " + std::to_string(params.k) + " segments of at least "
                                        + std::to_string(params.minSegmentSeconds) + " s do not fit in a "
                                        + std::to_string(n / featureMatrix->fps) + " s clip");

        const auto W = graph(params, subRange(progress, 0.3, 0.8));
        const ProgressCallback solverProgress = subRange(progress, 0.8, 1.0);
        Segmentation segmentation;
        switch (params.method) {
        case Method::Exact: {
            ExactNcutParams p;
            p.minSegmentFrames = minSegmentFrames;
            segmentation = ExactNcut::segment(*W, params.k, p, solverProgress);
            break;
        }
        case Method::Spectral: {
            SpectralNcutParams p;
            p.minSegmentFrames = minSegmentFrames;
            segmentation = SpectralNcut::segment(*W, params.k, p, solverProgress);
            break;
        }
        case Method::Pca:
            segmentation = PcaSegmenter::segment(featureMatrix->values, featureMatrix->fps, {}, solverProgress);
            break;
        case Method::Ppca:
            segmentation = PpcaSegmenter::segment(featureMatrix->values, featureMatrix->fps, {}, solverProgress);
            break;
        case Method::Gmm:
            segmentation = GmmSegmenter::segment(featureMatrix->values, featureMatrix->fps, params.k, {}, solverProgress);
            break;
        }
        if (segmentation.status != SegmentationStatus::Cancelled && std::isnan(segmentation.ncutValue))
            segmentation.ncutValue = contiguousNcutValue(*W, segmentation.cuts);

        result.status = segmentation.status;
        result.labels = segmentation.labels;
        result.ncutValue = segmentation.ncutValue;
        result.warnings = segmentation.warnings;
        result.cuts.reserve(segmentation.cuts.size());
        for (int cut : segmentation.cuts)
            result.cuts.push_back(m_clip->motion.frameNumber(featureMatrix->sourceRows[size_t(cut)]));
    } catch (const OperationCancelled&) {
        result = SegmentationResult{};
        result.params = requested;
        result.status = SegmentationStatus::Cancelled;
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

} // namespace motioncuts
