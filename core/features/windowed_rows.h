// SPDX-License-Identifier: MIT
#pragma once

#include "core/features/feature_matrix.h"
#include "core/features/principal_axes.h"

#include <string>
#include <vector>

namespace motioncuts {

/// FeatureSet::Windowed from its base features: every base column's mean and standard
/// deviation over a centred window of frames (clipped at the clip's ends), means in the left
/// half and spreads in the right, each half z-scored and scaled to unit total variance as one
/// block, constant columns dropped.
///
/// Made either whole (materialise) or a block of rows at a time for the PCA (fill, centred on
/// the kept columns' means). The whole matrix is n x 2d doubles: 525 MB for an hour of capture
/// at 30 fps, next to the base features and the clip, and the PCA reduces it to 48 columns
/// anyway. Blocks and the whole matrix hold the same bits: each value comes from the same
/// prefix sums (carried from block to block in row order) by the same expressions, and the
/// column statistics are computed once, in a fixed order that does not depend on where a
/// column sits in memory.
class WindowedRows final : public CentredRows {
public:
    /// `base` must outlive this object. Reads it in column passes: O(n) extra memory.
    WindowedRows(const Eigen::MatrixXd& base, const std::vector<std::string>& baseNames, double fps,
                 double windowSeconds);

    Eigen::Index rows() const override { return m_n; }
    Eigen::Index cols() const override { return Eigen::Index(m_names.size()); }
    /// The kept columns' names: "mean x" for every varying mean, then "std x".
    const std::vector<std::string>& names() const { return m_names; }
    /// The kept columns' means (what fill subtracts).
    const Eigen::RowVectorXd& columnMeans() const { return m_columnMeans; }

    /// The whole n x cols() matrix, normalised, not centred.
    Eigen::MatrixXd materialise() const;
    void fill(Eigen::Index first, Eigen::MatrixXf& block) override;
    /// Half the window's half-width: rows that far apart share three quarters of their
    /// window, so the sample finds the axes of all rows (the cuts on the splice benchmark and
    /// subject 86 are the same; the PCA's covariance was ~20 % of a whole `segment` run).
    Eigen::Index covarianceStep() const override;
    /// The sampled rows' window values are kept from the constructor's pass over the columns
    /// when there are fewer of them than windowed columns (the PCA's Gram path), so the PCA
    /// does not compute every row's windows once more to read one in covarianceStep().
    bool fillSampled(Eigen::MatrixXf& sampled) override;

private:
    /// Window mean and spread of base column c for rows [first, last), from prefix sums
    /// `sum`/`sumSq` whose element 0 is prefix index `offset` (frames before `offset` summed).
    void windowValues(const double* sum, const double* sumSq, Eigen::Index offset, Eigen::Index first,
                      Eigen::Index last, double* mean, double* spread) const;
    /// For every base column c, its window values for rows [first, last) handed to
    /// visit(c, means, spreads) (scratch, overwritten by the next call). `carried`: the prefix
    /// sums start from fill's carries, and the carries move on to the next block.
    template <typename Visit>
    void forEachColumn(Eigen::Index first, Eigen::Index last, bool carried, const Visit& visit) const;

    static constexpr int kGroup = 4; ///< base columns whose prefix sums are made together

    const Eigen::MatrixXd& m_base;
    Eigen::Index m_n = 0, m_d = 0;
    int m_half = 1;
    /// Per windowed column (2d: means, then spreads): its mean, the factor that normalises it,
    /// and its index among the kept columns (-1: constant, dropped).
    std::vector<double> m_mean, m_scale;
    std::vector<Eigen::Index> m_kept;
    std::vector<std::string> m_names;
    Eigen::RowVectorXd m_columnMeans;

    /// Window values (means, then spreads: 2d columns) of rows 0, step, 2 step..., before
    /// normalising; empty when not kept or once handed out.
    Eigen::MatrixXd m_sampled;

    /// fill's state: the prefix sums at the next block's first prefix index, per base column.
    Eigen::Index m_nextRow = 0;
    mutable std::vector<double> m_carrySum, m_carrySumSq;
    /// Scratch, reused: prefix sums, one column's window values, normalised values.
    mutable std::vector<double> m_sum, m_sumSq, m_values, m_spreads;
};

} // namespace motioncuts
