// SPDX-License-Identifier: MIT
#include "core/graph/motion_similarity_graph.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace motioncuts {

int MotionSimilarityGraph::bandFor(double sigmaFrames, double tolerance, int n)
{
    if (!(sigmaFrames > 0.0 && std::isfinite(sigmaFrames)))
        throw std::invalid_argument("MotionSimilarityGraph: sigma must be finite and > 0 (working frames)");
    if (!(tolerance > 0.0 && tolerance < 1.0))
        throw std::invalid_argument("MotionSimilarityGraph: tolerance must be in (0, 1)");
    if (n < 0)
        throw std::invalid_argument("MotionSimilarityGraph: negative frame count");
    const double band = std::ceil(sigmaFrames * std::log(1.0 / tolerance));
    return int(std::min<double>(band, double(std::max(n - 1, 0))));
}

namespace {

/// t(o) = exp(-o / sigma) for o = 0..band.
std::vector<float> temporalWeights(double sigmaFrames, int band)
{
    std::vector<float> t(std::size_t(band) + 1);
    for (int o = 0; o <= band; ++o)
        t[std::size_t(o)] = float(std::exp(-double(o) / sigmaFrames));
    return t;
}

/// graph(i, i + o) = w(i, i + o) * t(o) for o <= graph's band (graph may be w itself).
void weight(const BandedMatrix& w, const std::vector<float>& t, BandedMatrix& graph)
{
    const int n = graph.size();
    const int band = graph.bandwidth();
    for (int i = 0; i < n; ++i) {
        const float* src = w.upperRow(i);
        float* dst = graph.upperRow(i);
        const int last = std::min(band, n - 1 - i);
        // Eigen's packet loop: gcc does not vectorise the plain loop (unknown trip count).
        Eigen::Map<Eigen::ArrayXf>(dst, last + 1) =
            Eigen::Map<const Eigen::ArrayXf>(src, last + 1) * Eigen::Map<const Eigen::ArrayXf>(t.data(), last + 1);
    }
}

} // namespace

BandedMatrix MotionSimilarityGraph::build(const FrameSimilarity& similarity, double sigmaFrames, double tolerance)
{
    const int n = similarity.frameCount();
    const int band = bandFor(sigmaFrames, tolerance, n);
    if (similarity.maxOffset() < band)
        throw std::invalid_argument("MotionSimilarityGraph: frame similarity covers offsets up to "
                                    + std::to_string(similarity.maxOffset()) + " but sigma "
                                    + std::to_string(sigmaFrames) + " needs " + std::to_string(band));
    BandedMatrix graph(n, band, BandedMatrix::Fill::BandOnly); // weight() writes every entry
    weight(similarity.w, temporalWeights(sigmaFrames, band), graph);
    return graph;
}

BandedMatrix MotionSimilarityGraph::build(FrameSimilarity&& similarity, double sigmaFrames, double tolerance)
{
    const int n = similarity.frameCount();
    const int band = bandFor(sigmaFrames, tolerance, n);
    if (similarity.maxOffset() != band)
        return build(static_cast<const FrameSimilarity&>(similarity), sigmaFrames, tolerance);
    BandedMatrix graph = std::move(similarity.w);
    weight(graph, temporalWeights(sigmaFrames, band), graph);
    return graph;
}

} // namespace motioncuts
