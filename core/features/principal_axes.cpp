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
/// fallback.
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
    return out;
}

/// Signs each axis so that its largest-magnitude entry is positive: the output is
/// deterministic whichever solver ran (distances between frames do not depend on the signs).
void signAxes(Eigen::MatrixXd& vectors)
{
    for (Eigen::Index k = 0; k < vectors.cols(); ++k) {
        Eigen::Index at = 0;
        vectors.col(k).cwiseAbs().maxCoeff(&at);
        if (vectors(at, k) < 0.0)
            vectors.col(k) = -vectors.col(k);
    }
}

/// The `count` leading eigenpairs of the covariance S^T S / (m - 1) of the m sampled rows S
/// (m < d), from the m x m Gram matrix S S^T, which has the same nonzero eigenvalues: its
/// eigenvectors u give the covariance's as S^T u / |S^T u|. On 86_01 at 30 fps (608 columns,
/// every 7th of 1,145 rows: m = 164) the d x d covariance and its Lanczos solve took ~3.5x the
/// time. G is summed like the covariance (float products over at most kBlockRows columns, the
/// blocks added in double), so its error has the covariance's bound relative to the trace.
/// The axes are orthonormal to within Lanczos' residual (1e-5 |lambda|): 0.8-3.6e-6 measured on
/// 86_01 and 86_09 at 30 and 120 fps, below the float projection's rounding.
LeadingEigenpairs leadingCovarianceEigenpairsFromGram(const Eigen::MatrixXf& sampled, int count)
{
    const Eigen::Index m = sampled.rows(), d = sampled.cols();
    Eigen::MatrixXd gram = Eigen::MatrixXd::Zero(m, m);
    Eigen::MatrixXf blockGram(m, m);
    for (Eigen::Index c0 = 0; c0 < d; c0 += kBlockRows) {
        blockGram.setZero();
        blockGram.selfadjointView<Eigen::Lower>().rankUpdate(sampled.middleCols(c0, std::min(kBlockRows, d - c0)));
        gram.triangularView<Eigen::Lower>() += blockGram.cast<double>();
    }
    LeadingEigenpairs eig = leadingEigenpairs(gram, std::min<int>(count, int(m)));
    eig.values /= double(m - 1);
    // In float like the projection the axes are rounded for (a float sum of m products).
    eig.vectors = (sampled.transpose() * eig.vectors.cast<float>()).cast<double>();
    for (Eigen::Index k = 0; k < eig.vectors.cols(); ++k) {
        const double norm = eig.vectors.col(k).norm();
        if (norm > 0.0) // 0: no variance along it (the rows span fewer than m directions); left 0
            eig.vectors.col(k) /= norm;
    }
    return eig;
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
    // Only every step-th row enters the covariance (CentredRows::sampleStep), rows
    // 0, step, 2 step.... Fewer sampled rows than columns: the rows themselves are kept
    // (m x d < d x d) for the Gram path.
    const Eigen::Index step = source.sampleStep(), sampledRows = source.sampleCount();
    const bool gramPath = sampledRows < d;
    Eigen::MatrixXd covariance;
    Eigen::MatrixXf blockCovariance, kept;
    if (gramPath)
        kept.resize(sampledRows, d);
    else
        covariance = Eigen::MatrixXd::Zero(d, d), blockCovariance.resize(d, d);
    Eigen::MatrixXf block;
    Eigen::Index used = 0;
    Eigen::MatrixXf sampled;
    if (gramPath && source.fillSampled(kept))
        used = sampledRows;
    for (Eigen::Index r0 = 0; r0 < n && used < sampledRows; r0 += kBlockRows) {
        block.resize(std::min(kBlockRows, n - r0), d);
        source.fill(r0, block);
        const Eigen::Index offset = (step - r0 % step) % step; // the block's first sampled row
        if (offset >= block.rows())
            continue;
        const Eigen::Index count = (block.rows() - 1 - offset) / step + 1;
        if (step > 1)
            sampled = block(Eigen::seqN(offset, count, step), Eigen::all);
        const Eigen::MatrixXf& rows = step > 1 ? sampled : block;
        if (gramPath) {
            kept.middleRows(used, count) = rows;
        } else {
            blockCovariance.setZero();
            blockCovariance.selfadjointView<Eigen::Lower>().rankUpdate(rows.transpose());
            covariance.triangularView<Eigen::Lower>() += blockCovariance.cast<double>();
        }
        used += count;
    }
    // The energy is the trace (the sum of all eigenvalues), so only the leading axes are needed.
    const int wanted = std::max(1, std::min<int>(maxDimension, int(d)));
    double total = 0.0;
    LeadingEigenpairs eig;
    if (gramPath) {
        total = kept.cast<double>().squaredNorm() / double(used - 1);
        if (!(total > 0.0))
            return std::nullopt;
        eig = leadingCovarianceEigenpairsFromGram(kept, wanted);
    } else {
        covariance.triangularView<Eigen::Lower>() *= 1.0 / double(used - 1);
        total = covariance.trace();
        if (!(total > 0.0))
            return std::nullopt;
        eig = leadingEigenpairs(covariance, wanted);
    }
    signAxes(eig.vectors);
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
