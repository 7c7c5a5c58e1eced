// SPDX-License-Identifier: MIT
#include "core/segment/spectral_ncut.h"

#include "core/segment/contiguous_segments.h"
#include "core/segment/ncut_value.h"

#include <Eigen/Dense>
#include <Eigen/SVD>
#include <Spectra/SymEigsSolver.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

// y = D^-1/2 W D^-1/2 x on the banded W, for Spectra. Cancellation is checked per product,
// which is the only place the Lanczos iteration spends time.
class NormalizedAffinityOp {
public:
    using Scalar = double;

    NormalizedAffinityOp(const BandedMatrix& w, const Eigen::VectorXd& invSqrtDegree, const ProgressCallback& progress)
        : m_w(w), m_scale(invSqrtDegree), m_progress(progress), m_tmp(w.size())
    {
    }
    Eigen::Index rows() const { return m_w.size(); }
    Eigen::Index cols() const { return m_w.size(); }
    void perform_op(const double* x, double* y) const
    {
        if (m_progress && !m_progress(0.1 + 0.7 * (1.0 - 1.0 / (1.0 + 0.01 * double(++m_products)))))
            throw OperationCancelled{};
        const auto n = Eigen::Index(m_w.size());
        m_tmp = Eigen::Map<const Eigen::VectorXd>(x, n).cwiseProduct(m_scale);
        m_w.multiply(m_tmp.data(), y);
        Eigen::Map<Eigen::VectorXd>(y, n).array() *= m_scale.array();
    }

private:
    const BandedMatrix& m_w;
    const Eigen::VectorXd& m_scale;
    const ProgressCallback& m_progress;
    mutable Eigen::VectorXd m_tmp;
    mutable long m_products = 0;
};

Eigen::VectorXd inverseSqrtDegrees(const BandedMatrix& w)
{
    const std::vector<double> degrees = w.rowSums();
    Eigen::VectorXd s(w.size());
    for (int i = 0; i < w.size(); ++i)
        s[i] = degrees[std::size_t(i)] > 0.0 ? 1.0 / std::sqrt(degrees[std::size_t(i)]) : 0.0;
    return s;
}

SpectralEmbedding denseEmbedding(const BandedMatrix& w, const Eigen::VectorXd& s, int k)
{
    const int n = w.size();
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
            a(i, j) = s[i] * double(w(i, j)) * s[j];
    Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> solver(a);
    SpectralEmbedding e;
    if (solver.info() != Eigen::Success)
        e.status = SegmentationStatus::NotConverged;
    // Eigen sorts ascending; we want the largest first.
    e.eigenvalues = solver.eigenvalues().tail(k).reverse();
    e.eigenvectors = solver.eigenvectors().rightCols(k).rowwise().reverse();
    return e;
}

} // namespace

SpectralEmbedding SpectralNcut::embed(const BandedMatrix& W, int k, const SpectralNcutParams& params,
                                      const ProgressCallback& progress)
{
    const int n = W.size();
    if (k < 1 || k > n)
        throw std::invalid_argument("SpectralNcut: k must be in [1, N = " + std::to_string(n) + "], got "
                                    + std::to_string(k));
    if (!reportProgress(progress, 0.0))
        throw OperationCancelled{};
    const Eigen::VectorXd s = inverseSqrtDegrees(W);
    int ncv = std::min(n, std::max(2 * k + 1, k + 20));
    if (n < params.denseBelow || ncv >= n)
        return denseEmbedding(W, s, k);

    NormalizedAffinityOp op(W, s, progress);
    SpectralEmbedding e;
    for (int attempt = 0; attempt < 2; ++attempt) {
        Spectra::SymEigsSolver<NormalizedAffinityOp> eigs(op, k, ncv);
        eigs.init();
        eigs.compute(Spectra::SortRule::LargestAlge, params.maxIterations, params.tolerance);
        const bool converged = eigs.info() == Spectra::CompInfo::Successful;
        if (converged || attempt == 1) {
            e.eigenvalues = eigs.eigenvalues();
            e.eigenvectors = eigs.eigenvectors();
            e.status = converged ? SegmentationStatus::Ok : SegmentationStatus::NotConverged;
            break;
        }
        // A wider Krylov space helps clustered eigenvalues near 1; try once more.
        ncv = std::min(n - 1, 2 * ncv);
    }
    if (e.eigenvectors.cols() == 0) {
        // Nothing converged: fall back to the one eigenvector known exactly, D^1/2 1 (lambda = 1).
        Eigen::VectorXd v = s.cwiseInverse();
        for (int i = 0; i < n; ++i)
            if (!std::isfinite(v[i])) v[i] = 0.0;
        e.eigenvectors = v.normalized();
        e.eigenvalues = Eigen::VectorXd::Ones(1);
    }
    return e;
}

std::vector<int> SpectralNcut::discretise(const Eigen::MatrixXd& embedding, int maxIterations)
{
    const Eigen::Index n = embedding.rows();
    const Eigen::Index k = embedding.cols();
    std::vector<int> labels(std::size_t(n), 0);
    if (n == 0 || k <= 1)
        return labels;
    // Yu & Shi 2003, "Multiclass spectral clustering": normalise rows onto the unit sphere...
    Eigen::MatrixXd x = embedding;
    for (Eigen::Index i = 0; i < n; ++i) {
        const double norm = x.row(i).norm();
        if (norm > 0.0)
            x.row(i) /= norm;
    }
    // ...initialise the rotation with k rows as mutually orthogonal as possible (deterministic
    // start: frame 0)...
    Eigen::MatrixXd r(k, k);
    r.col(0) = x.row(0).transpose();
    Eigen::VectorXd c = Eigen::VectorXd::Zero(n);
    for (Eigen::Index j = 1; j < k; ++j) {
        c += (x * r.col(j - 1)).cwiseAbs();
        Eigen::Index best = 0;
        c.minCoeff(&best);
        r.col(j) = x.row(best).transpose();
    }
    // ...then alternate: nearest discrete partition for R, nearest rotation for that partition.
    double lastObjective = -1.0;
    for (int iteration = 0; iteration < std::max(1, maxIterations); ++iteration) {
        const Eigen::MatrixXd y = x * r;
        Eigen::MatrixXd m = Eigen::MatrixXd::Zero(k, k); // X_discrete^T X~
        for (Eigen::Index i = 0; i < n; ++i) {
            Eigen::Index label = 0;
            y.row(i).maxCoeff(&label);
            labels[std::size_t(i)] = int(label);
            m.row(label) += x.row(i);
        }
        Eigen::JacobiSVD<Eigen::MatrixXd> svd(m, Eigen::ComputeFullU | Eigen::ComputeFullV);
        const double objective = svd.singularValues().sum(); // ncut = 2 (N - objective)
        if (lastObjective >= 0.0 && std::abs(objective - lastObjective) <= 1e-12 * double(n))
            break;
        lastObjective = objective;
        r = svd.matrixV() * svd.matrixU().transpose();
    }
    const Eigen::MatrixXd y = x * r;
    for (Eigen::Index i = 0; i < n; ++i) {
        Eigen::Index label = 0;
        y.row(i).maxCoeff(&label);
        labels[std::size_t(i)] = int(label);
    }
    return labels;
}

Segmentation SpectralNcut::segment(const BandedMatrix& W, int k, const SpectralNcutParams& params,
                                   const ProgressCallback& progress)
{
    const int n = W.size();
    if (k < 1 || k > n)
        throw std::invalid_argument("SpectralNcut: k must be in [1, N = " + std::to_string(n) + "], got "
                                    + std::to_string(k));
    if (params.minSegmentFrames < 1)
        throw std::invalid_argument("SpectralNcut: minSegmentFrames must be >= 1");
    Segmentation result;
    result.labels = {0};

    bool hasEdges = false;
    for (int i = 0; i < n && !hasEdges; ++i) {
        const float* row = W.upperRow(i);
        for (int o = 1; o <= std::min(W.bandwidth(), n - 1 - i); ++o)
            if (row[o] != 0.0f) { hasEdges = true; break; }
    }
    if (!hasEdges) {
        result.status = SegmentationStatus::Degenerate;
        result.warnings.push_back("the graph has no edges between frames; nothing to segment");
        return result;
    }
    if (k == 1)
        return result;

    try {
        const SpectralEmbedding e = embed(W, k, params, progress);
        if (e.status != SegmentationStatus::Ok) {
            result.status = e.status;
            result.warnings.push_back("the eigensolver did not converge (" + std::to_string(e.eigenvectors.cols())
                                      + " of " + std::to_string(k)
                                      + " eigenvectors); the segmentation uses its best estimate");
        }
        if (!reportProgress(progress, 0.85))
            throw OperationCancelled{};
        const std::vector<int> frameLabels = discretise(e.eigenvectors, params.discretisationIterations);
        const ContiguousSegments runs = ContiguousSegments::fromFrameLabels(W, frameLabels, params.minSegmentFrames);
        result.cuts = runs.cuts;
        result.labels = runs.labels;
        result.ncutValue = contiguousNcutValue(W, result.cuts);
        if (!reportProgress(progress, 1.0))
            throw OperationCancelled{};
    } catch (const OperationCancelled&) {
        Segmentation cancelled;
        cancelled.status = SegmentationStatus::Cancelled;
        return cancelled;
    }
    return result;
}

} // namespace motioncuts
