// SPDX-License-Identifier: MIT
#include "core/graph/motion_similarity_graph.h"

#include <Eigen/Core>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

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

BandedMatrix MotionSimilarityGraph::build(const FrameSimilarity& similarity, double sigmaFrames, double tolerance)
{
    const int n = similarity.frameCount();
    const int band = bandFor(sigmaFrames, tolerance, n);
    if (similarity.maxOffset() < band)
        throw std::invalid_argument("MotionSimilarityGraph: frame similarity covers offsets up to "
                                    + std::to_string(similarity.maxOffset()) + " but sigma "
                                    + std::to_string(sigmaFrames) + " needs " + std::to_string(band));
    std::vector<float> t(std::size_t(band) + 1);
    for (int o = 0; o <= band; ++o)
        t[std::size_t(o)] = float(std::exp(-double(o) / sigmaFrames));

    BandedMatrix graph(n, band);
    for (int i = 0; i < n; ++i) {
        const float* src = similarity.w.upperRow(i);
        float* dst = graph.upperRow(i);
        const int last = std::min(band, n - 1 - i);
        // Eigen's packet loop: gcc does not vectorise the plain loop (unknown trip count).
        Eigen::Map<Eigen::ArrayXf>(dst, last + 1) =
            Eigen::Map<const Eigen::ArrayXf>(src, last + 1) * Eigen::Map<const Eigen::ArrayXf>(t.data(), last + 1);
    }
    return graph;
}

} // namespace motioncuts
