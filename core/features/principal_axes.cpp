// SPDX-License-Identifier: MIT
#include "core/features/principal_axes.h"

#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/DenseGenMatProd.h>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <utility>

namespace motioncuts {

namespace {

constexpr float kLanczosTolerance = 1e-5f;

/// The `count` largest eigenpairs of a symmetric matrix, largest first.
struct LeadingEigenpairs {
    Eigen::VectorXd values;
    Eigen::MatrixXd vectors; ///< d x count, orthonormal columns
};

/// Only the lower triangle of `symmetric` is read. When few axes of many are wanted, Lanczos
/// (Spectra) needs about 2 * count products with the matrix instead of a full dense
/// decomposition: on 86_01's 608 windowed columns and 48 axes, ~3 ms instead of ~70 ms. It runs
/// in float (the covariance is a sum of float products anyway): half the memory traffic per
/// product, 3.2 -> 1.8 ms there, and its subspace is within ~4e-5 of the double one (the bound
/// is derived in feature_extractor_test.cpp), so the number of axes chosen for an energy
/// fraction and the cuts are the same. The dense solver remains for small matrices and as a
/// fallback. Each axis is signed so that its largest-magnitude entry is positive (deterministic
/// output whichever solver ran; distances between frames do not depend on the signs).
LeadingEigenpairs leadingEigenpairs(const Eigen::MatrixXd& symmetric, int count)
{
    const int d = int(symmetric.cols());
    LeadingEigenpairs out;
    const int ncv = std::min(d, std::max(2 * count + 1, count + 20));
    bool solved = false;
    if (d >= 128 && ncv < d) {
        // Both triangles, for a general product: Eigen's symmetric one (reading one triangle)
        // vectorises poorly, and the solve took 1.8x the time with it (86_01 at 30 fps, 608
        // columns: 98 products either way, the cuts the same).
        Eigen::MatrixXf single = symmetric.cast<float>();
        single.triangularView<Eigen::StrictlyUpper>() = single.transpose();
        Spectra::DenseGenMatProd<float> op(single);
        Spectra::SymEigsSolver<Spectra::DenseGenMatProd<float>> lanczos(op, count, ncv);
        lanczos.init(); // Spectra's fixed-seed start vector: deterministic
        // Converged when each residual is below 1e-5 |lambda|: float can resolve that.
        lanczos.compute(Spectra::SortRule::LargestAlge, 1000, kLanczosTolerance);
        if (lanczos.info() == Spectra::CompInfo::Successful) {
            out.values = lanczos.eigenvalues().cast<double>();
            out.vectors = lanczos.eigenvectors().cast<double>();
            solved = true;
        }
    }
    if (!solved) {
        const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> dense(symmetric); // reads the lower triangle
        out.values = dense.eigenvalues().reverse().head(count);
        out.vectors = dense.eigenvectors().rowwise().reverse().leftCols(count);
    }
    for (int k = 0; k < out.vectors.cols(); ++k) {
        Eigen::Index at = 0;
        out.vectors.col(k).cwiseAbs().maxCoeff(&at);
        if (out.vectors(at, k) < 0.0)
            out.vectors.col(k) = -out.vectors.col(k);
    }
    return out;
}

} // namespace

MatrixCentredRows::MatrixCentredRows(const Eigen::MatrixXd& values)
    : m_values(values)
    , m_mean(values.colwise().mean())
{
}

void MatrixCentredRows::fill(Eigen::Index first, Eigen::MatrixXf& block)
{
    block = (m_values.middleRows(first, block.rows()).rowwise() - m_mean).cast<float>();
}

std::optional<Eigen::MatrixXd> projectOnPrincipalAxes(CentredRows& source, double energy, int maxDimension,
                                                      Eigen::MatrixXd storage)
{
    const Eigen::Index n = source.rows(), d = source.cols();
    if (n < 2 || d <= 1 || !(energy > 0.0))
        return std::nullopt;
    // Covariance is d x d (d <= a few hundred), cheaper than an SVD of the n x d data. It is the
    // sum of float rank updates over blocks of kBlockRows rows, each added into a double total:
    // float doubles the SIMD width (the whole `segment` process on 86_01: 160 -> 145 ms at
    // 120 fps, 36 -> 31.5 ms at 30 fps), and the blocking keeps float sums to kBlockRows terms:
    // ||E||_2 <= (gamma_kBlockRows + 3u) trace(C), u = 2^-24 (derived in
    // feature_extractor_test.cpp; typically ~1e-6 relative). The axes and energy fractions barely
    // move: the chosen dimension and the cuts are unchanged on 86_01/86_09 at 30 and 120 fps.
    Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(d, d);
    Eigen::MatrixXf blockCovariance(d, d);
    Eigen::MatrixXf block;
    // Only every step-th row enters the covariance (CentredRows::covarianceStep), rows
    // 0, step, 2 step...; the clamp keeps at least two.
    const Eigen::Index step = std::clamp<Eigen::Index>(source.covarianceStep(), 1, n - 1);
    Eigen::Index used = 0;
    Eigen::MatrixXf sampled;
    for (Eigen::Index r0 = 0; r0 < n; r0 += kBlockRows) {
        block.resize(std::min(kBlockRows, n - r0), d);
        source.fill(r0, block);
        const Eigen::Index offset = (step - r0 % step) % step; // the block's first sampled row
        if (offset >= block.rows())
            continue;
        const Eigen::Index count = (block.rows() - 1 - offset) / step + 1;
        if (step > 1)
            sampled = block(Eigen::seqN(offset, count, step), Eigen::all);
        blockCovariance.setZero();
        blockCovariance.selfadjointView<Eigen::Lower>().rankUpdate((step > 1 ? sampled : block).transpose());
        covariance.triangularView<Eigen::Lower>() += blockCovariance.cast<double>();
        used += count;
    }
    covariance.triangularView<Eigen::Lower>() *= 1.0 / double(used - 1);
    // The energy is the trace (the sum of all eigenvalues), so only the leading axes are needed.
    const double total = covariance.trace();
    if (!(total > 0.0))
        return std::nullopt;
    const LeadingEigenpairs eig = leadingEigenpairs(covariance, std::max(1, std::min<int>(maxDimension, int(d))));
    int keep = 0;
    double acc = 0.0;
    while (keep < int(eig.values.size()) && acc < energy * total)
        acc += std::max(eig.values[keep++], 0.0);
    keep = std::max(keep, 1);
    // The projection in float too: its relative error (~d u) is far below w's float storage.
    const Eigen::MatrixXf axes = eig.vectors.leftCols(keep).cast<float>();
    Eigen::MatrixXd projected = std::move(storage);
    if (projected.rows() == n && projected.cols() >= keep)
        projected.conservativeResize(n, keep); // column-major: the leading columns, realloc'd in place
    else
        projected.resize(n, keep);
    for (Eigen::Index r0 = 0; r0 < n; r0 += kBlockRows) {
        block.resize(std::min(kBlockRows, n - r0), d);
        source.fill(r0, block);
        projected.middleRows(r0, block.rows()) = (block * axes).cast<double>();
    }
    return projected;
}

} // namespace motioncuts
