// SPDX-License-Identifier: MIT
#include "core/engine/segmentation_engine.h"

#include "core/engine/heap_reuse.h"
#include "core/engine/memory_estimate.h"
#include "core/engine/parameter_suggestion.h"
#include "core/features/feature_extractor.h"
#include "core/graph/frame_similarity.h"
#include "core/graph/motion_similarity_graph.h"
#include "core/segment/behaviour_labels.h"
#include "core/segment/cut_window_ncut.h"
#include "core/segment/exact_ncut.h"
#include "core/segment/gmm_segmenter.h"
#include "core/segment/ncut_value.h"
#include "core/segment/pca_segmenter.h"
#include "core/segment/ppca_segmenter.h"
#include "core/segment/spectral_ncut.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <map>
#include <optional>
#include <stdexcept>
#include <string>
#include <tuple>

namespace motioncuts {

namespace {

/// Entries of t = exp(-|i-j|/sigma) below this are dropped from W (see MotionSimilarityGraph).
constexpr double kTemporalTolerance = kGraphTemporalTolerance;
/// The graph that re-places the windowed set's cuts is the windowed set's with a window this
/// fraction of the segmentation's (0.5 s for the default 1 s). Each cut may move by one
/// segmentation window. See SegmentationParams::refineCuts for what it buys.
constexpr double kRefinementWindowFraction = 0.5;

/// Identifies a feature matrix: the set, the working rate, the summary window and whether
/// it is projected onto its leading principal axes.
using FeatureKey = std::tuple<FeatureSet, double, double, bool>;

/// Scales one progress callback onto the sub-range [from, to].
ProgressCallback subRange(const ProgressCallback& progress, double from, double to)
{
    if (!progress)
        return {};
    return [progress, from, to](double f) { return progress(from + (to - from) * f); };
}

/// The features a graph is built on. Segmentation: the params' set; the rich sets carry a
/// few hundred correlated columns, and their leading principal axes keep the frame distances
/// (and so w) almost unchanged at a fraction of the cost. Refinement: the windowed set with a
/// shorter window, projected the same way. The baselines keep the unprojected rotations:
/// Barbic et al.'s methods do their own PCA.
FeatureKey featureKey(SegmentationEngine::Purpose purpose, const SegmentationParams& params)
{
    if (purpose == SegmentationEngine::Purpose::Refinement)
        return {FeatureSet::Windowed, params.workingFps, params.featureWindowSeconds * kRefinementWindowFraction, true};
    // The window only shapes the windowed set; keep one cache entry for the others.
    const double window = params.featureSet == FeatureSet::Windowed ? params.featureWindowSeconds : 0.0;
    const bool reduced = params.featureSet == FeatureSet::Windowed || params.featureSet == FeatureSet::JointAngles;
    return {params.featureSet, params.workingFps, window, reduced};
}

FeatureOptions featureOptionsFor(const FeatureKey& key)
{
    FeatureOptions options;
    options.workingFps = std::get<1>(key);
    if (std::get<2>(key) > 0.0)
        options.windowSeconds = std::get<2>(key);
    if (std::get<3>(key)) {
        options.reducedEnergy = 0.99;
        options.maxReducedDimension = 48;
    }
    return options;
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
    if (!(params.minSegmentSeconds >= 0.0) || !std::isfinite(params.minSegmentSeconds))
        throw std::invalid_argument("minimum segment duration must be a finite number of seconds >= 0");
}

bool isNcutMethod(Method method) { return method == Method::Exact || method == Method::Spectral; }

std::string secondsText(double seconds)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.2f s", seconds);
    return text;
}

/// A fixed K must fit the clip: at most one segment per working frame (GMM: one frame per
/// component), and for the ncut solvers K segments of the minimum duration.
void requireKFits(const SegmentationParams& params, int n, int minSegmentFrames, double fps)
{
    if (params.method == Method::Pca || params.method == Method::Ppca)
        return; // K is not an input of the online baselines
    if (params.k > n)
        throw std::invalid_argument("K = " + std::to_string(params.k) + " is more than the clip's " + std::to_string(n)
                                    + " working frames at " + std::to_string(int(std::lround(fps)))
                                    + " fps; lower K or raise the working rate");
    if (isNcutMethod(params.method) && params.k > 1 && int64_t(params.k) * minSegmentFrames > n)
        throw std::invalid_argument("K = " + std::to_string(params.k) + " segments of at least "
                                    + secondsText(params.minSegmentSeconds) + " do not fit in a "
                                    + secondsText(n / fps) + " clip; lower K or the minimum segment duration");
}

/// True when every working frame has the same feature vector (no columns left after
/// standardising, or all rows equal): nothing to segment, and w would be 1 everywhere.
bool featuresAreConstant(const FeatureMatrix& f)
{
    if (f.frameCount() < 2 || f.dimension() == 0)
        return true;
    const Eigen::ArrayXd spread = f.values.colwise().maxCoeff().array() - f.values.colwise().minCoeff().array();
    return !(spread.maxCoeff() > 0.0);
}

/// True when W has at least one positive entry off the diagonal (an edge between two frames).
bool hasEdges(const BandedMatrix& W)
{
    for (int i = 0; i < W.size(); ++i) {
        const float* row = W.upperRow(i);
        const int last = std::min(W.bandwidth(), W.size() - 1 - i);
        for (int o = 1; o <= last; ++o)
            if (row[o] > 0.0f)
                return true;
    }
    return false;
}

/// One segment covering the whole clip.
void setSingleSegment(SegmentationResult& result)
{
    result.cuts.clear();
    result.labels = {0};
    result.ncutValue = 0.0;
}

/// Where refineCuts may move each cut: within `radius` working frames, inside (0, n).
std::vector<std::pair<int, int>> cutWindowsAround(const std::vector<int>& cuts, int radius, int n)
{
    std::vector<std::pair<int, int>> windows;
    for (int cut : cuts)
        windows.emplace_back(std::max(1, cut - radius), std::min(n - 1, cut + radius));
    return windows;
}

/// The exact K-segment Ncut optimum on `fineW` with every cut in its window; `cuts` unchanged
/// when that restricted problem has no feasible answer.
std::vector<int> refineCuts(const BandedMatrix& fineW, const std::vector<int>& cuts,
                            const std::vector<std::pair<int, int>>& windows, int minSegmentFrames,
                            const ProgressCallback& progress)
{
    if (cuts.empty())
        return cuts;
    ExactNcutParams p;
    p.minSegmentFrames = minSegmentFrames;
    p.cutWindows = windows;
    const Segmentation refined = ExactNcut::segment(fineW, int(cuts.size()) + 1, p, progress);
    if (refined.status == SegmentationStatus::Cancelled)
        throw OperationCancelled{};
    if (!std::isfinite(refined.ncutValue) || refined.cuts.size() != cuts.size())
        return cuts;
    return refined.cuts;
}

/// Behaviour labels of the segments between `cuts`, one per segment.
using LabelsOf = std::function<std::vector<int>(const std::vector<int>& cuts)>;

/// The refinement's graph, built when the first solve's cuts are known.
using FineGraph = std::function<std::shared_ptr<const BandedMatrix>(const ProgressCallback&)>;

/// Runs result.params.method on the features / W (then refines the cuts on the graph
/// `fineGraph` builds, if given) and maps the cuts to source frame numbers. `releaseW`: this is
/// the last owner of W (a one-shot engine); it is freed before the refinement's graph is
/// built, keeping what the Ncut of the refined cuts on W needs (CutWindowNcut).
void segmentWith(SegmentationResult& result, const Clip& clip, const FeatureMatrix& features,
                 std::shared_ptr<const BandedMatrix> W, const FineGraph& fineGraph, bool releaseW,
                 int minSegmentFrames, const LabelsOf& labelsOf, const ProgressCallback& progress)
{
    const SegmentationParams& params = result.params;
    // With a refinement the first solve reports up to 0.3, the refinement's graph to 0.6, its
    // solve the rest.
    const bool refining = fineGraph && isNcutMethod(params.method);
    const ProgressCallback solverProgress = refining ? subRange(progress, 0.0, 0.3) : progress;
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
        segmentation = PcaSegmenter::segment(features.values, features.fps, {}, progress);
        break;
    case Method::Ppca:
        segmentation = PpcaSegmenter::segment(features.values, features.fps, {}, progress);
        break;
    case Method::Gmm:
        segmentation = GmmSegmenter::segment(features.values, features.fps, params.k, {}, progress);
        break;
    }
    if (segmentation.status == SegmentationStatus::Cancelled)
        throw OperationCancelled{};

    // The solvers promise strictly increasing cuts inside the clip and one label per segment;
    // a broken promise is a bug to surface, not a result to show.
    const int n = features.frameCount();
    for (size_t c = 0; c < segmentation.cuts.size(); ++c)
        if (segmentation.cuts[c] <= (c ? segmentation.cuts[c - 1] : 0) || segmentation.cuts[c] >= n)
            throw std::logic_error(std::string(methodName(params.method)) + " returned invalid cuts (cut "
                                   + std::to_string(segmentation.cuts[c]) + " of " + std::to_string(n) + " frames)");
    if (segmentation.labels.size() != segmentation.cuts.size() + 1)
        throw std::logic_error(std::string(methodName(params.method)) + " returned "
                               + std::to_string(segmentation.labels.size()) + " labels for "
                               + std::to_string(segmentation.cuts.size() + 1) + " segments");

    if (refining) {
        const int radius = std::max(1, int(std::lround(params.featureWindowSeconds * features.fps)));
        const auto windows = cutWindowsAround(segmentation.cuts, radius, n);
        std::optional<CutWindowNcut> ncutOnW;
        if (releaseW) {
            ncutOnW.emplace(*W, windows);
            W.reset();
        }
        segmentation.cuts = refineCuts(*fineGraph(subRange(progress, 0.3, 0.6)), segmentation.cuts, windows,
                                       minSegmentFrames, subRange(progress, 0.6, 1.0));
        // Of the refined cuts on W: the same bits either way.
        segmentation.ncutValue = ncutOnW ? (*ncutOnW)(segmentation.cuts) : contiguousNcutValue(*W, segmentation.cuts);
    }
    if (isNcutMethod(params.method)) {
        // The solvers number the segments (or, spectral, their embedding's clusters); a label
        // should instead name a behaviour wherever it recurs.
        segmentation.labels = labelsOf(segmentation.cuts);
    }
    if (!refining && !std::isfinite(segmentation.ncutValue))
        segmentation.ncutValue = contiguousNcutValue(*W, segmentation.cuts);
    result.status = segmentation.status;
    if (!std::isfinite(segmentation.ncutValue)) {
        result.status = SegmentationStatus::Degenerate;
        segmentation.warnings.push_back("the Ncut value of this segmentation is not finite (a segment without association)");
        segmentation.ncutValue = 0.0;
    }
    result.labels = segmentation.labels;
    result.ncutValue = segmentation.ncutValue;
    result.warnings.insert(result.warnings.end(), segmentation.warnings.begin(), segmentation.warnings.end());
    result.cuts.reserve(segmentation.cuts.size());
    for (int cut : segmentation.cuts)
        result.cuts.push_back(clip.motion.frameNumber(features.sourceRows[size_t(cut)]));
}

} // namespace

struct SegmentationEngine::Cache {
    std::map<FeatureKey, std::shared_ptr<const FeatureMatrix>> features;
    std::map<FeatureKey, std::shared_ptr<const FrameSimilarity>> similarity;
    std::map<std::pair<FeatureKey, double>, std::shared_ptr<const BandedMatrix>> graphs;
    /// w(i, i+1) of the last w computed per feature key, and its band: the views' curve,
    /// kept when w itself is turned into W (N floats instead of recomputing the band).
    std::map<FeatureKey, std::pair<int, std::vector<float>>> neighbourCurves;
    /// The last run's labels and what they were computed from: a sigma change that leaves
    /// the cuts where they were (the usual case) does not group the same segments again.
    struct Labels {
        FeatureKey features;
        int behaviours = 0;
        std::vector<int> cuts;
        std::vector<int> labels;
    };
    std::optional<Labels> lastLabels;
};

SegmentationEngine::SegmentationEngine(std::shared_ptr<const Clip> clip, Caching caching)
    : m_clip(std::move(clip))
    , m_caching(caching)
    , m_cache(std::make_unique<Cache>())
{
    if (!m_clip)
        throw std::invalid_argument("SegmentationEngine needs a clip");
}

SegmentationEngine::~SegmentationEngine() = default;

std::shared_ptr<const FeatureMatrix> SegmentationEngine::features(const SegmentationParams& params,
                                                                  const ProgressCallback& progress)
{
    return featuresFor(Purpose::Segmentation, params, progress);
}

std::shared_ptr<const FeatureMatrix> SegmentationEngine::featuresFor(Purpose purpose, const SegmentationParams& params,
                                                                     const ProgressCallback& progress)
{
    std::lock_guard lock(m_mutex);
    const FeatureKey key = featureKey(purpose, params);
    auto& slot = m_cache->features[key];
    if (!slot && m_clip->motion.frameCount() > 0)
        requireFeaturesFit(params); // before extracting them
    if (!slot)
        slot = std::make_shared<const FeatureMatrix>(
            FeatureExtractor::extract(*m_clip, std::get<0>(key), featureOptionsFor(key), progress));
    return slot;
}

void SegmentationEngine::requireFeaturesFit(const SegmentationParams& params) const
{
    MemoryEstimate estimate = estimateSegmentationMemory(*m_clip, params);
    estimate.featureKeptBytes = estimate.similarityBytes = estimate.graphBytes = estimate.solverBytes = 0;
    estimate.refinementBytes = 0;
    requireWithinBudget(estimate, params.memoryBudgetBytes);
}

void SegmentationEngine::makeRefinedRunsFeatures(const SegmentationParams& params, const ProgressCallback& progress)
{
    std::lock_guard lock(m_mutex);
    const FeatureKey keys[] = {featureKey(Purpose::Segmentation, params), featureKey(Purpose::Refinement, params)};
    const auto cached = [&](const FeatureKey& key) {
        const auto found = m_cache->features.find(key);
        return found != m_cache->features.end() && found->second;
    };
    if (m_clip->motion.frameCount() == 0 || cached(keys[0]) || cached(keys[1]))
        return;
    requireFeaturesFit(params);
    std::vector<FeatureMatrix> sets =
        FeatureExtractor::extractWindowed(*m_clip, {featureOptionsFor(keys[0]), featureOptionsFor(keys[1])}, progress);
    for (int s = 0; s < 2; ++s)
        m_cache->features[keys[s]] = std::make_shared<const FeatureMatrix>(std::move(sets[std::size_t(s)]));
}

std::shared_ptr<const BandedMatrix> SegmentationEngine::graph(const SegmentationParams& params,
                                                              const ProgressCallback& progress)
{
    return graphFor(Purpose::Segmentation, params, progress);
}

std::shared_ptr<const BandedMatrix> SegmentationEngine::graphFor(Purpose purpose, const SegmentationParams& params,
                                                                 const ProgressCallback& progress)
{
    std::lock_guard lock(m_mutex);
    const FeatureKey featuresKey = featureKey(purpose, params);
    const auto key = std::make_pair(featuresKey, params.sigmaFrames);
    if (auto found = m_cache->graphs.find(key); found != m_cache->graphs.end())
        return found->second;

    const auto featureMatrix = featuresFor(purpose, params, subRange(progress, 0.0, 0.4));
    const int n = featureMatrix->frameCount();
    const int band = MotionSimilarityGraph::bandFor(params.sigmaFrames, kTemporalTolerance, n);
    // Memory budget: the frame similarity and W for this band (and the solver after them)
    // must fit before either is allocated.
    const int budgetK = std::max(1, params.autoK ? SuggestionOptions{}.maxK : params.k);
    auto estimate = [&](SimilarityUse use) {
        MemoryEstimate e = estimateMemory(n, featureMatrix->dimension(), std::get<0>(featuresKey), band, params.method, budgetK, 0, use);
        e.featureBytes = 0; // extraction is over; only the kept matrix remains
        return e;
    };
    // An interactive engine keeps w for quick sigma changes where w and W fit together;
    // otherwise (a long clip) this W is built in w's place and a sigma change recomputes w.
    bool inPlace = m_caching == Caching::OneShot;
    if (!inPlace && estimate(SimilarityUse::Kept).totalBytes() > params.memoryBudgetBytes)
        inPlace = true;
    requireWithinBudget(estimate(inPlace ? SimilarityUse::TurnedIntoGraph : SimilarityUse::Kept), params.memoryBudgetBytes);
    // w's bandwidth is the median distance over the band (FrameSimilarity), so a cached w is
    // valid only for the same band: one computed for a wider band would give other cuts than
    // a fresh run. (Short clips, where the band is the whole clip, share one w for every sigma.)
    std::shared_ptr<const BandedMatrix> graph;
    // Only the frame similarities of these params' two graphs stay cached: one per feature
    // set, rate or window tried would otherwise pile up over an editing session.
    const FeatureKey segmentationKey = featureKey(Purpose::Segmentation, params);
    const FeatureKey refinementKey = featureKey(Purpose::Refinement, params);
    const auto otherParams = [&](const auto& entry) { return entry.first != segmentationKey && entry.first != refinementKey; };
    std::erase_if(m_cache->similarity, otherParams);
    std::erase_if(m_cache->neighbourCurves, otherParams);
    // Keep recent graphs for quick back-and-forth on sigma, within ~256 MB in all: at 15,000
    // working frames one W is ~80 MB, at 1,000 frames ~4 MB. Room is made before the new one
    // is built, so a long clip never holds an old W next to the new w. The map is keyed, not
    // ordered by age, so this drops an arbitrary one: good enough for a few entries.
    constexpr std::size_t kGraphCacheBytes = std::size_t(256) << 20;
    const std::size_t graphBytes = std::size_t(n) * std::size_t(band + 1) * sizeof(float);
    // At least two: a run's W and its refinement's, which the views and a K change reuse.
    const std::size_t keep = std::clamp<std::size_t>(kGraphCacheBytes / std::max<std::size_t>(1, graphBytes), 2, 4);
    while (!m_cache->graphs.empty() && m_cache->graphs.size() >= keep)
        m_cache->graphs.erase(m_cache->graphs.begin());
    auto& similarity = m_cache->similarity[featuresKey];
    if (similarity && similarity->maxOffset() != band)
        similarity.reset(); // before the new one is allocated
    if (!similarity) {
        if (m_caching == Caching::OneShot && graphBytes > kKeptBlockBytes)
            releaseFreeHeapHoles(); // W cannot grow into them; their pages would stay resident
        FrameSimilarity computed = FrameSimilarity::compute(featureMatrix->values, band, {}, subRange(progress, 0.4, 0.9));
        m_cache->neighbourCurves[featuresKey] = {band, computed.neighbourSimilarity()};
        if (inPlace) // never two N x band matrices alive
            graph = std::make_shared<const BandedMatrix>(
                MotionSimilarityGraph::build(std::move(computed), params.sigmaFrames, kTemporalTolerance));
        else
            similarity = std::make_shared<const FrameSimilarity>(std::move(computed));
    }
    if (!graph)
        graph = std::make_shared<const BandedMatrix>(
            MotionSimilarityGraph::build(*similarity, params.sigmaFrames, kTemporalTolerance));
    if (!similarity)
        m_cache->similarity.erase(featuresKey);
    m_cache->graphs.emplace(key, graph);
    return graph;
}

std::vector<float> SegmentationEngine::neighbourSimilarity(const SegmentationParams& params)
{
    std::lock_guard lock(m_mutex);
    SegmentationParams p = params;
    if (!(p.sigmaFrames > 0.0))
        p.sigmaFrames = 1.0;
    const auto f = features(p);
    const int band = MotionSimilarityGraph::bandFor(p.sigmaFrames, kTemporalTolerance, f->frameCount());
    graph(p); // computes w unless W came from the graph cache after w moved to another band
    const auto curve = m_cache->neighbourCurves.find(featureKey(Purpose::Segmentation, p));
    if (curve != m_cache->neighbourCurves.end() && curve->second.first == band)
        return curve->second.second;
    // w's bandwidth depends on the band: compute this band's.
    return FrameSimilarity::compute(f->values, band).neighbourSimilarity();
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
    if (m_clip->motion.frameCount() == 0)
        throw std::invalid_argument("the clip has no frames: nothing to segment");
    // Refuse before allocating anything proportional to the clip (never swap the machine);
    // graphFor builds W in w's place where keeping both would not fit.
    requireWithinBudget(estimateSegmentationMemory(*m_clip, requested, SimilarityUse::TurnedIntoGraph),
                        requested.memoryBudgetBytes);
    SegmentationResult result;
    result.params = requested;
    try {
        const bool refining = isNcutMethod(requested.method) && requested.refineCuts
                              && requested.featureSet == FeatureSet::Windowed;
        // A fixed K of 1 has no cuts to refine.
        const bool refinementFeatures = refining && (requested.autoK || requested.k > 1);
        if (refinementFeatures)
            makeRefinedRunsFeatures(requested, subRange(progress, 0.0, 0.3));
        const auto featureMatrix = features(requested, subRange(progress, 0.0, refining ? 0.2 : 0.3));
        const int n = featureMatrix->frameCount();
        const double fps = featureMatrix->fps;
        SegmentationParams& params = result.params;
        const bool ncut = isNcutMethod(params.method);
        const int minSegmentFrames = std::max(1, int(std::lround(params.minSegmentSeconds * fps)));

        // A fixed K that cannot fit is the caller's error, reported before any search.
        if (!params.autoK)
            requireKFits(params, n, minSegmentFrames, fps);

        if (featuresAreConstant(*featureMatrix)) {
            // No feature varies (a single frame, or a clip that never moves): every frame is
            // alike and w = 1 everywhere, so any cut would be arbitrary.
            result.status = SegmentationStatus::Degenerate;
            result.warnings.push_back("all " + std::to_string(n) + " working frames have the same features"
                                      + " (the clip does not move): nothing to segment, the result is one segment");
            setSingleSegment(result);
            if (params.autoK)
                params.k = 1;
            if (params.autoSigma)
                params.sigmaFrames = SuggestionOptions{}.sigmaSeconds.front() * fps;
        } else {
            // The refinement's features before any W (one order of stages for every caching;
            // made above with the segmentation's unless one of the two was cached): made after
            // W is freed, they landed partly in holes whose pages had been returned before W
            // (releaseFreeHeapHoles), faulting them back (+0.13 GB at the peak for an hour of
            // capture).
            if (refinementFeatures)
                featuresFor(Purpose::Refinement, params, subRange(progress, 0.2, 0.3));
            if (params.autoSigma || params.autoK) {
                // Room for fewer than two segments of the minimum duration: K is 1.
                const bool roomForTwo = n / minSegmentFrames >= 2;
                if (params.autoK && !roomForTwo) {
                    params.autoK = false;
                    params.k = 1;
                    result.warnings.push_back("automatic K: the clip (" + secondsText(n / fps)
                                              + ") is too short for two segments of at least "
                                              + secondsText(params.minSegmentSeconds) + "; K = 1");
                }
                if (params.autoSigma && n < minSegmentFrames) {
                    // Too short for the suggestion's ncut solve; sigma only weighs a 1-segment result.
                    params.autoSigma = false;
                    params.sigmaFrames = SuggestionOptions{}.sigmaSeconds.front() * fps;
                }
                if (params.autoSigma || params.autoK) {
                    const ParameterSuggestion suggestion =
                        suggestParameters(*this, params, subRange(progress, 0.3, 0.7));
                    if (params.autoSigma)
                        params.sigmaFrames = suggestion.sigmaFrames;
                    if (params.autoK)
                        params.k = suggestion.k;
                }
                params.autoSigma = requested.autoSigma;
                params.autoK = requested.autoK;
                SegmentationParams fixed = params;
                fixed.autoK = false;
                requireKFits(fixed, n, minSegmentFrames, fps);
            }

            if (ncut && params.k == 1) {
                // One segment: no cut to search for, and Ncut(V) = 0 by definition.
                setSingleSegment(result);
            } else {
                auto W = graph(params, subRange(progress, 0.3, 0.8));
                const bool edgeless = !hasEdges(*W);
                if (edgeless)
                    result.warnings.push_back("at sigma = " + std::to_string(params.sigmaFrames)
                                              + " working frames the graph has no edges between frames"
                                              + " (exp(-1/sigma) is 0): every partition has Ncut 0; raise sigma");
                if (ncut && edgeless) {
                    result.status = SegmentationStatus::Degenerate;
                    setSingleSegment(result);
                } else {
                    // A one-shot engine drops a big W from its cache before the refinement's
                    // graph is built, so that the two are never held together.
                    const bool releaseW = m_caching == Caching::OneShot && W->memoryBytes() > kKeptBlockBytes;
                    FineGraph fineGraph;
                    if (refining)
                        fineGraph = [&](const ProgressCallback& fineProgress) {
                            if (releaseW)
                                m_cache->graphs.erase(std::make_pair(featureKey(Purpose::Segmentation, params),
                                                                     params.sigmaFrames));
                            return graphFor(Purpose::Refinement, params, fineProgress);
                        };
                    const FeatureKey labelKey = featureKey(Purpose::Segmentation, params);
                    const LabelsOf labelsOf = [&](const std::vector<int>& cuts) {
                        auto& last = m_cache->lastLabels;
                        if (last && last->features == labelKey && last->behaviours == params.behaviours
                            && last->cuts == cuts)
                            return last->labels;
                        BehaviourLabelParams labelParams;
                        labelParams.behaviours = params.behaviours;
                        last = Cache::Labels{labelKey, params.behaviours, cuts,
                                             behaviourLabels(featureMatrix->values, cuts, labelParams)};
                        return last->labels;
                    };
                    segmentWith(result, *m_clip, *featureMatrix, std::move(W), fineGraph, releaseW, minSegmentFrames,
                                labelsOf, subRange(progress, 0.8, 1.0));
                }
            }
        }
    } catch (const OperationCancelled&) {
        result.status = SegmentationStatus::Cancelled;
    }
    if (result.status == SegmentationStatus::Cancelled) {
        result = SegmentationResult{};
        result.params = requested;
        result.status = SegmentationStatus::Cancelled;
    }
    result.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    return result;
}

} // namespace motioncuts
