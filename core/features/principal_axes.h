// SPDX-License-Identifier: MIT
#pragma once

#include <Eigen/Core>

#include <algorithm>

#include <optional>

namespace motioncuts {

/// The rows of an n x d feature matrix, centred on its column means and rounded to float (what
/// the covariance and the projection read), handed out a block at a time. The matrix itself
/// need not exist: windowed features are made block by block (see WindowedRows).
class CentredRows {
public:
    virtual ~CentredRows() = default;
    virtual Eigen::Index rows() const = 0;
    virtual Eigen::Index cols() const = 0;
    /// Rows [first, first + block.rows()) into `block` (already sized block.rows() x cols()).
    /// Each pass asks for consecutive blocks from row 0; there may be several passes.
    virtual void fill(Eigen::Index first, Eigen::MatrixXf& block) = 0;
    /// The covariance reads only rows 0, step, 2 step... (the projection reads them all):
    /// rows that change slowly from one to the next give nearly the same axes from a sample
    /// at a fraction of the cost. 1 (every row) unless the rows say otherwise.
    virtual Eigen::Index covarianceStep() const { return 1; }
    /// covarianceStep() as the covariance uses it (at most rows() - 1: at least two rows are
    /// read), and how many rows it reads: 0, step, 2 step...
    Eigen::Index sampleStep() const
    {
        return std::clamp<Eigen::Index>(covarianceStep(), 1, std::max<Eigen::Index>(1, rows() - 1));
    }
    Eigen::Index sampleCount() const { return rows() > 0 ? (rows() - 1) / sampleStep() + 1 : 0; }
    /// Rows 0, step, 2 step... (step = sampleStep()), all of them, into `sampled` (already
    /// sized sampleCount() x cols()), with the bits fill gives them, when the source already
    /// holds them; false (nothing written) makes the caller read them through fill. Called at
    /// most once: a source may release them.
    virtual bool fillSampled(Eigen::MatrixXf& sampled)
    {
        (void)sampled;
        return false;
    }
};

/// An existing matrix as CentredRows.
class MatrixCentredRows final : public CentredRows {
public:
    explicit MatrixCentredRows(const Eigen::MatrixXd& values);
    Eigen::Index rows() const override { return m_values.rows(); }
    Eigen::Index cols() const override { return m_values.cols(); }
    void fill(Eigen::Index first, Eigen::MatrixXf& block) override;

private:
    const Eigen::MatrixXd& m_values;
    Eigen::RowVectorXd m_mean;
};

/// The rows projected on their leading principal axes, as many as keep `energy` of the total
/// variance and at most `maxDimension` (n x that, double). nullopt when there is nothing to
/// reduce: fewer than two rows, at most one column, energy <= 0 or no variance.
///
/// Reads the rows twice (covariance of every rows.covarianceStep()-th row, then the projection
/// of all) in blocks of kBlockRows: memory is the d x d covariance (or, when fewer rows are
/// sampled than there are columns, those m rows and their m x m Gram matrix) and one block,
/// not a centred copy of the n x d matrix.
///
/// `storage`, when it has n rows and at least as many columns as are kept, becomes the result
/// (its leading columns, shrunk in place): a caller can allocate it before the temporaries the
/// rows are made from, so that their memory, once freed, is not held below the result.
std::optional<Eigen::MatrixXd> projectOnPrincipalAxes(CentredRows& rows, double energy, int maxDimension,
                                                      Eigen::MatrixXd storage = {});

/// Rows per block of projectOnPrincipalAxes. Also the length of its float sums (see the bound
/// derived in feature_extractor_test.cpp), so it is fixed, not tuned per machine.
inline constexpr Eigen::Index kBlockRows = 256;

} // namespace motioncuts
