// SPDX-License-Identifier: MIT
#pragma once

#include "core/graph/banded_matrix.h"
#include "core/graph/frame_similarity.h"

namespace motioncuts {

/// The paper's motion similarity graph (MSG): W(i, j) = w(i, j) * t(|i - j|) with the temporal
/// proximity t(k) = exp(-k / sigma), sigma in working frames.
///
/// Truncation. Entries whose t is below `tolerance` are dropped: the band is
///   band = min(N - 1, ceil(sigma * ln(1 / tolerance))),
/// so every dropped offset is k = band + 1 + m (m >= 0) with band >= sigma ln(1/tol), hence
/// t(k) = exp(-band / sigma) * exp(-(1 + m) / sigma) <= tol * exp(-(1 + m) / sigma). Since
/// 0 <= w <= 1, the mass dropped from row i on one side is at most
///   sum_{m >= 0} tol * exp(-(1 + m) / sigma) = tol / (exp(1 / sigma) - 1) <= tol * sigma
/// (using e^x - 1 >= x), and at most 2 * tol * sigma over both sides. So each degree d_i
/// changes by at most 2 tol sigma (while d_i >= W(i, i) = 1), and assoc(A, V) and
/// cut(A, V\A) by at most 2 tol sigma |A|. With the default tol = 1e-4 and sigma = 150 that is
/// <= 0.03 per frame against degrees that are typically O(sigma).
class MotionSimilarityGraph {
public:
    /// Band (maximum |i - j| kept) for this sigma (working frames, > 0), tolerance in (0, 1)
    /// and N frames. Throws std::invalid_argument on sigma <= 0, tolerance outside (0, 1), n < 0.
    static int bandFor(double sigmaFrames, double tolerance, int n);

    /// W for one sigma from a cached frame similarity (no exp per entry: t is tabulated per
    /// offset). Throws std::invalid_argument when similarity.maxOffset() < bandFor(...):
    /// the caller must recompute the FrameSimilarity with a larger offset.
    static BandedMatrix build(const FrameSimilarity& similarity, double sigmaFrames, double tolerance = 1e-4);
    /// As above, reusing the similarity's storage for W when its band is exactly the one
    /// needed (no second N x band matrix alive); otherwise a copy as above.
    static BandedMatrix build(FrameSimilarity&& similarity, double sigmaFrames, double tolerance = 1e-4);
};

} // namespace motioncuts
