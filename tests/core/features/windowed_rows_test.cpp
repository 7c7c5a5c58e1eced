// SPDX-License-Identifier: MIT
// WindowedRows: the windowed features a block of rows at a time hold the same bits as the
// whole matrix, whatever the block size, and the streamed PCA matches the PCA of the matrix.
#include "core/features/windowed_rows.h"

#include "core/features/feature_extractor.h"
#include "core/io/demo_clip.h"

#include <gtest/gtest.h>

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
    FeatureMatrix whole = FeatureExtractor::extract(clip, FeatureSet::Windowed, options);
    FeatureExtractor::reduceDimension(whole, 0.99, 48);
    ASSERT_EQ(streamed.values.rows(), whole.values.rows());
    ASSERT_EQ(streamed.values.cols(), whole.values.cols());
    EXPECT_EQ(streamed.names, whole.names);
    // The two centre the normalised columns on 0 and on their computed means (~1e-17 apart),
    // so a float rounding may differ here and there: nearness, at float precision.
    EXPECT_LT((streamed.values - whole.values).cwiseAbs().maxCoeff(), 1e-5 * whole.values.cwiseAbs().maxCoeff());
}

} // namespace
} // namespace motioncuts
