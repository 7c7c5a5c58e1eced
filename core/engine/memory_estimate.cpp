// SPDX-License-Identifier: MIT
#include "core/engine/memory_estimate.h"

#include "core/engine/parameter_suggestion.h"
#include "core/features/feature_extractor.h"
#include "core/graph/motion_similarity_graph.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace motioncuts {

namespace {

using Bytes = std::size_t;

constexpr Bytes kDouble = sizeof(double);
constexpr Bytes kFloat = sizeof(float);

/// The rich sets are projected onto at most this many principal axes (see the engine).
constexpr int kReducedColumns = 48;

bool isReduced(FeatureSet set) { return set == FeatureSet::Windowed || set == FeatureSet::JointAngles; }

Bytes exactSolverBytes(Bytes n, Bytes k, Bytes band)
{
    // F (double) and arg (int) for K + 1 layers, block minima, six 1-D prefix tables, the
    // short-run window.
    return (k + 1) * (n + 1) * (kDouble + sizeof(int)) + (k + 1) * (n / 64 + 1) * kDouble + 6 * (n + 1) * kDouble
        + (band + 2) * kDouble;
}

Bytes methodSolverBytes(Method method, Bytes n, Bytes k, Bytes band, Bytes keptColumns)
{
    switch (method) {
    case Method::Exact:
        return exactSolverBytes(n, k, band);
    case Method::Spectral: {
        if (n < 200) // dense: the matrix, the solver's copy and its eigenvectors
            return 3 * n * n * kDouble;
        // Lanczos basis (ncv may double on a retry) and its work copy, the embedding.
        const Bytes ncv = std::min(n, std::max(2 * k + 1, k + 20));
        return 2 * (2 * ncv) * n * kDouble + 3 * n * k * kDouble;
    }
    case Method::Pca:
    case Method::Ppca:
    case Method::Gmm:
        // A few copies of the (reduced) data plus per-frame responsibilities.
        return 4 * n * keptColumns * kDouble + n * k * kDouble;
    }
    return 0;
}

} // namespace

std::size_t MemoryEstimate::totalBytes() const
{
    return std::max(featureBytes, featureKeptBytes + similarityBytes + graphBytes + solverBytes + refinementBytes);
}

MemoryEstimate estimateMemory(int workingFrames, int featureColumns, FeatureSet set, int band, Method method, int k,
                              int joints, SimilarityUse similarity)
{
    if (workingFrames < 0 || featureColumns < 0 || band < 0 || k < 0 || joints < 0)
        throw std::invalid_argument("estimateMemory: negative frame count, column count, band, K or joints");
    MemoryEstimate e;
    e.workingFrames = workingFrames;
    e.band = std::min(band, std::max(workingFrames - 1, 0));
    e.featureColumns = featureColumns;
    const Bytes n = Bytes(workingFrames), cols = Bytes(featureColumns), b = Bytes(e.band);

    // Extraction, an upper bound: the windowed set holds the joint-angle matrix, its mean and
    // spread halves, their temporaries and the float centred copy of the dimension reduction:
    // five copies. Measured on an hour at 120 fps (108,000 working frames, 353 columns): the
    // whole `segment` process peaks at 1.7 GB with the 0.2 GB clip; this estimates 1.7 GB.
    const Bytes copies = set == FeatureSet::Windowed ? 5 : isReduced(set) ? 4 : 2;
    // Poses (joint positions, root rotation and its heading inverse, the sines and cosines of
    // every channel, at most 3 per joint plus the root's 3) while the blocks are built.
    const Bytes poses = set == FeatureSet::Quaternions
        ? 0
        : n * (Bytes(joints) * 3 * kDouble + 18 * kDouble + 2 * (3 * Bytes(joints) + 3) * kDouble);
    e.featureBytes = copies * n * cols * kDouble + poses;
    const Bytes keptColumns = isReduced(set) ? std::min<Bytes>(cols, kReducedColumns) : cols;
    e.featureKeptBytes = n * keptColumns * kDouble + n * sizeof(int);

    const Bytes blockRows = std::clamp<Bytes>(b, 32, 256);
    e.similarityBytes = n * (b + 1) * kFloat + blockRows * (blockRows + b) * kDouble + 200000 * kFloat;
    e.graphBytes = similarity == SimilarityUse::Kept ? n * (b + 1) * kFloat : 0; // in place: w's bytes
    e.solverBytes = methodSolverBytes(method, n, Bytes(k), b, keptColumns);
    return e;
}

MemoryEstimate estimateSegmentationMemory(const Clip& clip, const SegmentationParams& params, SimilarityUse similarity)
{
    const Motion& motion = clip.motion;
    const Skeleton& skeleton = clip.skeleton;
    const int n = motion.fps > 0.0 && params.workingFps > 0.0
        ? int(FeatureExtractor::sampleRows(motion.frameCount(), motion.fps, params.workingFps).size())
        : 0;
    const double fps = motion.fps > 0.0 && params.workingFps > 0.0
        ? motion.fps / std::max(1.0, motion.fps / params.workingFps)
        : 1.0;

    // Raw columns per set, as FeatureExtractor builds them.
    const int joints = int(skeleton.joints.size());
    int rotatedJoints = 0; // joints below the root with rotation channels: 9 columns each
    for (size_t b = 0; b < skeleton.joints.size(); ++b)
        if (!skeleton.isRootChain(int(b)))
            for (Channel c : skeleton.joints[b].channels)
                if (isRotation(c)) {
                    ++rotatedJoints;
                    break;
                }
    const int others = std::max(joints - 1, 0);
    const int jointAngleColumns = 9 * rotatedJoints + 7 + 3 * others + 4;
    int columns = 0;
    switch (params.featureSet) {
    case FeatureSet::RootDistances: columns = others; break;
    case FeatureSet::JointAngles:
    case FeatureSet::Windowed: columns = jointAngleColumns; break;
    case FeatureSet::Quaternions: columns = 4 * others; break;
    }

    // Sigma: the largest one the run will build a graph for.
    double sigma = params.sigmaFrames;
    const SuggestionOptions suggestion;
    if (params.autoSigma && !suggestion.sigmaSeconds.empty()) {
        const double duration = n / fps;
        sigma = 0.0;
        for (double s : suggestion.sigmaSeconds)
            if (s <= std::max(suggestion.sigmaSeconds.front(), duration / 2.0))
                sigma = std::max(sigma, s * fps);
    }
    const int band = sigma > 0.0 && std::isfinite(sigma) ? MotionSimilarityGraph::bandFor(sigma, kGraphTemporalTolerance, n) : 0;
    const int k = std::max(1, params.autoK ? suggestion.maxK : params.k);

    MemoryEstimate e = estimateMemory(n, columns, params.featureSet, band, params.method, k, joints, similarity);
    if (params.autoK) // the K search is one exact solve for every K up to maxK
        e.solverBytes = std::max(e.solverBytes, exactSolverBytes(Bytes(n), Bytes(suggestion.maxK), Bytes(e.band)));
    if (params.refineCuts && params.featureSet == FeatureSet::Windowed
        && (params.method == Method::Exact || params.method == Method::Spectral)) {
        const MemoryEstimate fine =
            estimateMemory(n, columns, FeatureSet::Windowed, band, Method::Exact, k, joints, similarity);
        e.refinementBytes = fine.featureKeptBytes + fine.similarityBytes + fine.graphBytes;
    }
    return e;
}

std::string formatBytes(std::size_t bytes)
{
    const char* units[] = {"bytes", "kB", "MB", "GB", "TB"};
    double value = double(bytes);
    int unit = 0;
    while (value >= 1024.0 && unit < 4) {
        value /= 1024.0;
        ++unit;
    }
    char text[32];
    std::snprintf(text, sizeof text, unit == 0 ? "%.0f %s" : "%.1f %s", value, units[unit]);
    return text;
}

void requireWithinBudget(const MemoryEstimate& estimate, std::size_t budgetBytes)
{
    if (estimate.totalBytes() <= budgetBytes)
        return;
    throw std::invalid_argument(
        "segmenting this clip needs about " + formatBytes(estimate.totalBytes()) + " for "
        + std::to_string(estimate.workingFrames) + " working frames and a band of " + std::to_string(estimate.band)
        + " frames, more than the memory budget of " + formatBytes(budgetBytes)
        + "; lower sigma or the working rate (the band is about 9.2 sigma), or segment a shorter part of the clip"
          " (or raise SegmentationParams::memoryBudgetBytes)");
}

} // namespace motioncuts
