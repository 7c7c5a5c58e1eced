// SPDX-License-Identifier: MIT
// FeatureExtractor::reduceDimension (the PCA the engine applies to the rich feature sets):
// checked against a dense eigen-decomposition on seeded data, on both of its solver paths
// (Lanczos for many columns, dense for few).
#include "core/features/feature_extractor.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <random>

namespace motioncuts {
namespace {

/// n x d data with column spreads `spread` (descending) along random orthonormal axes, plus
/// an offset: a seeded matrix whose principal axes and energies are known.
FeatureMatrix plantedData(int n, const Eigen::VectorXd& spread, unsigned seed)
{
    const int d = int(spread.size());
    std::mt19937 rng(seed);
    std::normal_distribution<double> normal;
    Eigen::MatrixXd z(n, d), g(d, d);
    for (Eigen::Index i = 0; i < z.size(); ++i)
        z.data()[i] = normal(rng);
    for (Eigen::Index i = 0; i < g.size(); ++i)
        g.data()[i] = normal(rng);
    const Eigen::MatrixXd rotation = Eigen::HouseholderQR<Eigen::MatrixXd>(g).householderQ();
    FeatureMatrix f;
    f.values = (z * spread.asDiagonal() * rotation.transpose()).rowwise() + Eigen::RowVectorXd::Constant(d, 3.0);
    for (int c = 0; c < d; ++c)
        f.names.push_back(std::to_string(c));
    return f;
}

/// The dense reference: dimension chosen for `energy` (cap maxDimension) and the projection.
Eigen::MatrixXd denseReference(const Eigen::MatrixXd& x, double energy, int maxDimension)
{
    const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
    const Eigen::MatrixXd covariance = centred.transpose() * centred / double(x.rows() - 1);
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(covariance);
    const Eigen::VectorXd values = eig.eigenvalues().reverse();
    int keep = 0;
    double acc = 0.0;
    while (keep < int(values.size()) && keep < maxDimension && acc < energy * values.sum())
        acc += values[keep++];
    return centred * eig.eigenvectors().rowwise().reverse().leftCols(keep);
}

/// Largest sine of the principal angles between the column spans of the projections, via
/// their n x n Gram matrices (invariant to signs and rotations inside the subspace).
double gramDifference(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b)
{
    const Eigen::MatrixXd ga = a * a.transpose(), gb = b * b.transpose();
    return (ga - gb).norm() / ga.norm();
}

TEST(FeatureExtractorReduceDimension, ManyColumnsMatchesDenseEigenOnSeededData)
{
    // 300 columns (the Lanczos path), a smoothly decaying spectrum: 99% needs 40-odd axes.
    Eigen::VectorXd spread(300);
    for (int c = 0; c < 300; ++c)
        spread[c] = std::exp(-0.06 * c);
    FeatureMatrix f = plantedData(900, spread, 7);
    const Eigen::MatrixXd reference = denseReference(f.values, 0.99, 48);
    FeatureExtractor::reduceDimension(f, 0.99, 48);
    ASSERT_EQ(f.values.cols(), reference.cols());
    EXPECT_GT(f.values.cols(), 20);
    EXPECT_LT(f.values.cols(), 48);
    EXPECT_EQ(f.names.size(), std::size_t(f.values.cols()));
    EXPECT_LT(gramDifference(f.values, reference), 1e-9);
    // Columns are uncorrelated and sorted by variance, like principal components.
    const Eigen::MatrixXd cov = f.values.transpose() * f.values / double(f.values.rows() - 1);
    for (int a = 0; a < cov.cols(); ++a) {
        if (a + 1 < cov.cols()) {
            EXPECT_GE(cov(a, a), cov(a + 1, a + 1));
        }
        for (int b = 0; b < a; ++b)
            EXPECT_NEAR(cov(a, b), 0.0, 1e-9 * cov(0, 0));
    }
}

TEST(FeatureExtractorReduceDimension, CapsTheDimensionOnAFlatSpectrum)
{
    FeatureMatrix f = plantedData(500, Eigen::VectorXd::Ones(200), 11);
    const Eigen::MatrixXd reference = denseReference(f.values, 0.99, 48);
    FeatureExtractor::reduceDimension(f, 0.99, 48);
    ASSERT_EQ(f.values.cols(), 48);
    // A flat spectrum has no well-defined leading subspace, so compare energies, not spans.
    EXPECT_NEAR(f.values.squaredNorm(), reference.squaredNorm(), 1e-6 * reference.squaredNorm());
}

TEST(FeatureExtractorReduceDimension, KeepsExactlyThePlantedAxes)
{
    Eigen::VectorXd spread = Eigen::VectorXd::Constant(160, 1e-3);
    spread.head(5).setConstant(1.0);
    FeatureMatrix f = plantedData(400, spread, 3);
    const Eigen::MatrixXd reference = denseReference(f.values, 0.99, 48);
    FeatureExtractor::reduceDimension(f, 0.99, 48);
    EXPECT_EQ(f.values.cols(), 5);
    EXPECT_LT(gramDifference(f.values, reference), 1e-9);
}

TEST(FeatureExtractorReduceDimension, FewColumnsUseTheDenseSolver)
{
    Eigen::VectorXd spread(12);
    for (int c = 0; c < 12; ++c)
        spread[c] = 1.0 / (1.0 + c);
    FeatureMatrix f = plantedData(200, spread, 5);
    const Eigen::MatrixXd reference = denseReference(f.values, 0.9, 64);
    FeatureExtractor::reduceDimension(f, 0.9, 64);
    ASSERT_EQ(f.values.cols(), reference.cols());
    EXPECT_LT(gramDifference(f.values, reference), 1e-12);
}

TEST(FeatureExtractorReduceDimension, ProjectionIsDeterministic)
{
    Eigen::VectorXd spread(200);
    for (int c = 0; c < 200; ++c)
        spread[c] = std::exp(-0.05 * c);
    FeatureMatrix a = plantedData(300, spread, 9), b = a;
    FeatureExtractor::reduceDimension(a, 0.99, 48);
    FeatureExtractor::reduceDimension(b, 0.99, 48);
    EXPECT_EQ(a.values, b.values);
}

} // namespace
} // namespace motioncuts
