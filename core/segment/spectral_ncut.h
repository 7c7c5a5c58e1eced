// SPDX-License-Identifier: MIT
#pragma once

#include "core/graph/banded_matrix.h"
#include "core/progress.h"
#include "core/segment/segmentation.h"

#include <Eigen/Core>

namespace motioncuts {

struct SpectralNcutParams {
    int minSegmentFrames = 1;       ///< runs shorter than this (working frames) are merged away
    int maxIterations = 1000;       ///< Lanczos restarts (Spectra maxit)
    double tolerance = 1e-10;       ///< Spectra relative tolerance on the Ritz values
    int denseBelow = 200;           ///< N below this uses a dense eigensolver
    int discretisationIterations = 100; ///< Yu-Shi rotation iterations at most
};

/// Eigen-decomposition used by SpectralNcut (exposed for tests and diagnostics).
struct SpectralEmbedding {
    Eigen::VectorXd eigenvalues;  ///< largest first, of A = D^-1/2 W D^-1/2 (so 1 - these are the Laplacian's smallest)
    Eigen::MatrixXd eigenvectors; ///< N x k, orthonormal columns, eigenvectors of A
    SegmentationStatus status = SegmentationStatus::Ok;
};

/// The paper's method (Shi & Malik normalized cuts, K-way by Yu & Shi 2003):
/// the K largest eigenvectors of D^-1/2 W D^-1/2 (Spectra Lanczos on the banded W, or dense
/// for small N), rows normalised and rotated to the nearest discrete K-partition, then made
/// temporally contiguous: segments are runs of equal cluster label, runs shorter than
/// minSegmentFrames are merged into their more strongly connected neighbour. The number of
/// segments can exceed K (a cluster may recur); labels name the clusters.
class SpectralNcut {
public:
    /// Segments the graph W (N working frames) into K clusters. cuts/labels are in W's frame
    /// indices; ncutValue is the contiguous Ncut of the reported segments on W.
    /// Status: NotConverged when Lanczos did not converge (result from its best estimate),
    /// Cancelled (empty result) when `progress` returned false, Degenerate when W has no edges.
    /// Throws std::invalid_argument on k < 1, k > N, minSegmentFrames < 1.
    static Segmentation segment(const BandedMatrix& W, int k, const SpectralNcutParams& params = {},
                                const ProgressCallback& progress = {});

    /// The k leading eigenpairs of D^-1/2 W D^-1/2. Throws OperationCancelled on cancel.
    static SpectralEmbedding embed(const BandedMatrix& W, int k, const SpectralNcutParams& params = {},
                                   const ProgressCallback& progress = {});

    /// Yu & Shi discretisation of an N x k embedding: per-frame cluster labels in [0, k).
    static std::vector<int> discretise(const Eigen::MatrixXd& embedding, int maxIterations = 100);
};

} // namespace motioncuts
