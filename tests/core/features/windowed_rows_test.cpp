// SPDX-License-Identifier: MIT
// WindowedRows: the windowed features a block of rows at a time hold the same bits as the
// whole matrix, whatever the block size, and the streamed PCA matches the PCA of the matrix.
#include "core/features/windowed_rows.h"

#include "core/features/feature_extractor.h"
#include "core/io/demo_clip.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <optional>
#include <stdexcept>

namespace motioncuts {
namespace {

TEST(WindowedRows, BlocksOfAnySizeHoldTheWholeMatrixsBits)
{
    const Clip clip = makeDemoClip();
    for (double fps : {30.0, 120.0}) {
        FeatureOptions options;
        options.workingFps = fps;
        const FeatureMatrix base = FeatureExtractor::extract(clip, FeatureSet::JointAngles, options);
        WindowedRows rows(base.values, base.names, fps, 1.0);
        const Eigen::MatrixXd whole = rows.materialise();
        ASSERT_EQ(whole.rows(), base.values.rows());
        ASSERT_EQ(Eigen::Index(rows.names().size()), whole.cols());
        const Eigen::MatrixXf expected = (whole.rowwise() - rows.columnMeans()).cast<float>();
        // 1 and 7: blocks shorter than a window; 256: the PCA's; n: one block.
        for (const Eigen::Index size : {Eigen::Index(1), Eigen::Index(7), Eigen::Index(256), whole.rows()}) {
            SCOPED_TRACE(::testing::Message() << fps << " fps, blocks of " << size);
            for (int pass = 0; pass < 2; ++pass) { // a second pass starts again from row 0
                Eigen::MatrixXf block;
                for (Eigen::Index r0 = 0; r0 < whole.rows(); r0 += size) {
                    block.resize(std::min(size, whole.rows() - r0), whole.cols());
                    rows.fill(r0, block);
                    ASSERT_TRUE(block == expected.middleRows(r0, block.rows())) << "rows from " << r0;
                }
            }
        }
    }
}

TEST(WindowedRows, BlocksMustComeInRowOrder)
{
    const Clip clip = makeDemoClip();
    const FeatureMatrix base = FeatureExtractor::extract(clip, FeatureSet::JointAngles);
    WindowedRows rows(base.values, base.names, 30.0, 1.0);
    Eigen::MatrixXf block(10, rows.cols());
    EXPECT_THROW(rows.fill(10, block), std::logic_error);
    rows.fill(0, block);
    EXPECT_THROW(rows.fill(20, block), std::logic_error);
    EXPECT_NO_THROW(rows.fill(10, block));
}

TEST(WindowedRows, TheKeptSampleHoldsTheBitsFillGivesItsRows)
{
    const Clip clip = makeDemoClip();
    const FeatureMatrix base = FeatureExtractor::extract(clip, FeatureSet::JointAngles);
    WindowedRows rows(base.values, base.names, 30.0, 1.0);
    const Eigen::Index step = rows.covarianceStep(), m = (rows.rows() - 1) / step + 1;
    ASSERT_GT(step, 1);
    ASSERT_LT(m, rows.cols()) << "the demo clip must be short enough for the PCA's Gram path";
    Eigen::MatrixXf whole(rows.rows(), rows.cols());
    rows.fill(0, whole);
    Eigen::MatrixXf sampled(m, rows.cols());
    ASSERT_TRUE(rows.fillSampled(sampled));
    EXPECT_TRUE(sampled == whole(Eigen::seqN(0, m, step), Eigen::all));
    EXPECT_FALSE(rows.fillSampled(sampled)) << "handed out once, then released";
    Eigen::MatrixXf wrongHeight(m + 1, rows.cols());
    EXPECT_FALSE(WindowedRows(base.values, base.names, 30.0, 1.0).fillSampled(wrongHeight));
    // Every row sampled (a window of one frame): nothing kept, the PCA reads through fill.
    WindowedRows everyRow(base.values, base.names, 30.0, 1.0 / 30.0);
    ASSERT_EQ(everyRow.covarianceStep(), 1);
    Eigen::MatrixXf all(everyRow.rows(), everyRow.cols());
    EXPECT_FALSE(everyRow.fillSampled(all));
}

/// A materialised matrix read as the PCA reads WindowedRows: every `step`-th row for the covariance.
class SampledMatrixRows final : public CentredRows {
public:
    SampledMatrixRows(const Eigen::MatrixXd& values, Eigen::Index step)
        : m_rows(values)
        , m_step(step)
    {
    }
    Eigen::Index rows() const override { return m_rows.rows(); }
    Eigen::Index cols() const override { return m_rows.cols(); }
    void fill(Eigen::Index first, Eigen::MatrixXf& block) override { m_rows.fill(first, block); }
    Eigen::Index covarianceStep() const override { return m_step; }

private:
    MatrixCentredRows m_rows;
    Eigen::Index m_step;
};

/// Squared distances between every pair of rows (what the similarity graph is made of).
Eigen::MatrixXd pairwiseSquaredDistances(const Eigen::MatrixXd& x)
{
    const Eigen::VectorXd norms = x.rowwise().squaredNorm();
    Eigen::MatrixXd d = -2.0 * x * x.transpose();
    d.colwise() += norms;
    d.rowwise() += norms.transpose();
    return d;
}

TEST(WindowedRows, TheCovarianceReadsEveryRowWithinHalfAWindow)
{
    const Clip clip = makeDemoClip();
    const FeatureMatrix base = FeatureExtractor::extract(clip, FeatureSet::JointAngles);
    // Half-widths 15 and 8 frames (1 and 0.5 s at 30 fps), 60 (1 s at 120 fps), 1 (a 1-frame window).
    EXPECT_EQ(WindowedRows(base.values, base.names, 30.0, 1.0).covarianceStep(), 7);
    EXPECT_EQ(WindowedRows(base.values, base.names, 30.0, 0.5).covarianceStep(), 4);
    EXPECT_EQ(WindowedRows(base.values, base.names, 120.0, 1.0).covarianceStep(), 30);
    EXPECT_EQ(WindowedRows(base.values, base.names, 30.0, 1.0 / 30.0).covarianceStep(), 1);
}

TEST(WindowedRows, TheStreamedPcaIsThePcaOfTheWholeMatrix)
{
    const Clip clip = makeDemoClip();
    FeatureOptions options;
    const FeatureMatrix streamed = [&] {
        FeatureOptions reduced = options;
        reduced.reducedEnergy = 0.99;
        reduced.maxReducedDimension = 48;
        return FeatureExtractor::extract(clip, FeatureSet::Windowed, reduced);
    }();
    const FeatureMatrix base = FeatureExtractor::extract(clip, FeatureSet::JointAngles, options);
    const WindowedRows windowed(base.values, base.names, options.workingFps, options.windowSeconds);
    const Eigen::MatrixXd whole = windowed.materialise();
    SampledMatrixRows sampled(whole, windowed.covarianceStep());
    const std::optional<Eigen::MatrixXd> reference = projectOnPrincipalAxes(sampled, 0.99, 48);
    ASSERT_TRUE(reference.has_value());
    ASSERT_EQ(streamed.values.rows(), reference->rows());
    ASSERT_EQ(streamed.values.cols(), reference->cols());
    // The two centre the normalised columns on 0 and on their computed means (~1e-17 apart),
    // so a float rounding may differ here and there: nearness, at float precision.
    EXPECT_LT((streamed.values - *reference).cwiseAbs().maxCoeff(), 1e-5 * reference->cwiseAbs().maxCoeff());
}

TEST(WindowedRows, AxesFromEveryStepthRowKeepTheDistancesBetweenFrames)
{
    // Neighbouring rows share most of their window, so the covariance of every step-th row
    // finds nearly the axes of all rows: the frames' distances, which the graph is made of,
    // barely move. (On the splice benchmark and subject 86 the cuts are the same.)
    const Clip clip = makeDemoClip();
    for (double windowSeconds : {1.0, 0.5}) {
        SCOPED_TRACE(::testing::Message() << windowSeconds << " s window");
        const FeatureMatrix base = FeatureExtractor::extract(clip, FeatureSet::JointAngles);
        const WindowedRows windowed(base.values, base.names, 30.0, windowSeconds);
        ASSERT_GT(windowed.covarianceStep(), 1);
        const Eigen::MatrixXd whole = windowed.materialise();
        SampledMatrixRows everyRow(whole, 1), everyStepthRow(whole, windowed.covarianceStep());
        const std::optional<Eigen::MatrixXd> all = projectOnPrincipalAxes(everyRow, 0.99, 48);
        const std::optional<Eigen::MatrixXd> some = projectOnPrincipalAxes(everyStepthRow, 0.99, 48);
        ASSERT_TRUE(all && some);
        EXPECT_NEAR(double(some->cols()), double(all->cols()), 2.0);
        const Eigen::MatrixXd exact = pairwiseSquaredDistances(*all);
        const double error = (pairwiseSquaredDistances(*some) - exact).cwiseAbs().maxCoeff() / exact.maxCoeff();
        EXPECT_LT(error, 0.02);
        EXPECT_GT(error, 0.0) << "the two PCAs read different rows; identical distances mean the step was ignored";
        std::printf("[ info ] %.2f s window: distances off by at most %.4f of the largest\n", windowSeconds, error);
    }
}

} // namespace
} // namespace motioncuts
