// SPDX-License-Identifier: MIT
// FeatureExtractor::reduceDimension (the PCA the engine applies to the rich feature sets):
// checked against a dense eigen-decomposition on seeded data, on both of its solver paths
// (Lanczos for many columns, dense for few).
#include "core/features/feature_extractor.h"
#include "core/features/principal_axes.h"

#include "core/io/demo_clip.h"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/QR>

#include <cmath>
#include <optional>
#include <random>
#include <stdexcept>
#include <utility>
#include <vector>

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

/// reduceDimension accumulates the covariance as float rank updates of at most 256 rows, added
/// in double. Its error E against the double covariance C: rounding the centred entries to
/// float (x' = x(1 + e), |e| <= u = 2^-24) moves each product by <= (2u + u^2)|x_a x_b|, and a
/// float sum of B <= 256 products is off by <= gamma_B sum |x'_a x'_b|, gamma_B = B u / (1 - B u),
/// in any summation order; the double sums over blocks add ~1e-16. So
///   |E_ab| <= (gamma_256 + 3u) sum_k |x_ka x_kb| / (n - 1) <= (gamma_256 + 3u) sqrt(C_aa C_bb)
/// (Cauchy-Schwarz), hence ||E||_2 <= ||E||_F <= (gamma_256 + 3u) trace(C) =: eps.
///
/// With many columns (`lanczos`) the axes come from Lanczos in float on fl(C + E): they are exact
/// eigenvectors of C + E + F, where F holds the rounding of the matrix to float (<= u ||C||_F),
/// the float products (<= gamma_d ||C||_F) and the residual Lanczos accepts (1e-5 |lambda|, from
/// feature_extractor.cpp), each <= its factor times trace(C).
double gamma(double count) { const double u = std::ldexp(1.0, -24); return count * u / (1.0 - count * u); }

double floatCovarianceBound(const Eigen::MatrixXd& x, bool lanczos = false)
{
    const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
    const double u = std::ldexp(1.0, -24);
    const double factor = gamma(256.0) + 3.0 * u + (lanczos ? u + gamma(double(x.cols())) + 1e-5 : 0.0);
    return factor * centred.squaredNorm() / double(x.rows() - 1);
}

/// The projection is a float product of the rounded centred data with the rounded axes: each
/// entry is off by <= (gamma_d + 2u) ||x_i|| (unit axes), so the projection P' of rank `keep` has
/// ||P' - P||_F <= r ||P||_F, r = (gamma_d + 2u) sqrt(keep) ||X||_F / ||P||_F, and its Gram
/// matrix ||P'P'^T - PP^T||_F <= (2r + r^2) ||P||_F^2 <= sqrt(keep) (2r + r^2) ||PP^T||_F.
double floatProjectionBound(const Eigen::MatrixXd& x, const Eigen::MatrixXd& reference)
{
    const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
    const double keep = double(reference.cols());
    const double u = std::ldexp(1.0, -24);
    const double r = (gamma(double(x.cols())) + 2.0 * u) * std::sqrt(keep) * centred.norm() / reference.norm();
    return std::sqrt(keep) * (2.0 * r + r * r);
}

/// Bound on gramDifference between the projections on the leading `keep` axes of C and of
/// C + E: with X = U S W^T, ||X (P - Q) X^T||_F <= s_1^2 ||P - Q||_F <= ||X P X^T||_F ||P - Q||_F,
/// ||P - Q||_F = sqrt(2) ||sin Theta||_F <= sqrt(2 keep) eps / (delta - eps) (Davis-Kahan,
/// delta = lambda_keep - lambda_keep+1 of C, valid while delta > eps).
double subspaceBound(const Eigen::MatrixXd& x, int keep, bool lanczos)
{
    const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
    const Eigen::VectorXd values =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(centred.transpose() * centred / double(x.rows() - 1))
            .eigenvalues()
            .reverse();
    const double eps = floatCovarianceBound(x, lanczos);
    const double delta = values[keep - 1] - values[keep];
    return delta > eps ? std::sqrt(2.0 * keep) * eps / (delta - eps) : 1.0;
}

/// First-order version weighted by variance, for small gaps: in C's eigenbasis the kept and
/// dropped axes i <= keep < j mix by (Q - P)_ij ~ E_ij / (lambda_i - lambda_j), |E_ij| <= eps, so
///   ||X (P - Q) X^T||_F / ||X P X^T||_F
///     ~<= eps sqrt(2 sum_{i <= keep < j} lambda_i lambda_j / (lambda_i - lambda_j)^2) / sqrt(sum_{i <= keep} lambda_i^2).
double weightedSubspaceBound(const Eigen::MatrixXd& x, int keep, bool lanczos)
{
    const Eigen::MatrixXd centred = x.rowwise() - x.colwise().mean();
    const Eigen::VectorXd values =
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(centred.transpose() * centred / double(x.rows() - 1))
            .eigenvalues()
            .reverse();
    double mixing = 0.0, kept = 0.0;
    for (int i = 0; i < keep; ++i) {
        kept += values[i] * values[i];
        for (int j = keep; j < int(values.size()); ++j)
            mixing += std::max(values[j], 0.0) * values[i] / ((values[i] - values[j]) * (values[i] - values[j]));
    }
    return floatCovarianceBound(x, lanczos) * std::sqrt(2.0 * mixing / kept);
}

/// `rows` planted rows of 300 columns (the Lanczos path) with a smoothly decaying spectrum, where
/// 99% needs 40-odd axes: the projection matches the dense reference within the bounds above,
/// and its columns are uncorrelated and sorted by variance, like principal components.
void expectTheDenseReferencesAxes(int rows, unsigned seed)
{
    Eigen::VectorXd spread(300);
    for (int c = 0; c < 300; ++c)
        spread[c] = std::exp(-0.06 * c);
    FeatureMatrix f = plantedData(rows, spread, seed);
    const Eigen::MatrixXd reference = denseReference(f.values, 0.99, 48);
    const double eps = floatCovarianceBound(f.values, true);
    const double bound = weightedSubspaceBound(f.values, int(reference.cols()), true)
                         + floatProjectionBound(f.values, reference);
    FeatureExtractor::reduceDimension(f, 0.99, 48);
    ASSERT_EQ(f.values.cols(), reference.cols());
    EXPECT_GT(f.values.cols(), 20);
    EXPECT_LT(f.values.cols(), 48);
    EXPECT_EQ(f.names.size(), std::size_t(f.values.cols()));
    EXPECT_LT(bound, 1e-2) << "the bound must stay small enough to tell a wrong subspace apart";
    EXPECT_LT(gramDifference(f.values, reference), 1e-9 + bound);
    const Eigen::MatrixXd cov = f.values.transpose() * f.values / double(f.values.rows() - 1);
    for (int a = 0; a < cov.cols(); ++a) {
        if (a + 1 < cov.cols()) {
            EXPECT_GE(cov(a, a), cov(a + 1, a + 1));
        }
        for (int b = 0; b < a; ++b)
            // V^T (C + E + F) V is diagonal, so off-diagonal <= ||E + F||_2, plus the projection's rounding.
            EXPECT_NEAR(cov(a, b), 0.0, 1e-9 * cov(0, 0) + eps + bound * cov(0, 0));
    }
}

TEST(FeatureExtractorReduceDimension, ManyColumnsMatchesDenseEigenOnSeededData)
{
    expectTheDenseReferencesAxes(900, 7);
}

TEST(FeatureExtractorReduceDimension, FewerRowsThanColumnsMatchesDenseEigenOnSeededData)
{
    // 160 rows: the covariance's axes come from the 160 x 160 Gram matrix (the path the
    // windowed set's sampled rows take). Its float error relative to its trace is the
    // covariance's, and the gap in units of that trace the same, so the same bounds hold.
    expectTheDenseReferencesAxes(160, 13);
}

TEST(FeatureExtractorReduceDimension, CapsTheDimensionOnAFlatSpectrum)
{
    FeatureMatrix f = plantedData(500, Eigen::VectorXd::Ones(200), 11);
    const Eigen::MatrixXd reference = denseReference(f.values, 0.99, 48);
    const double rounding = floatProjectionBound(f.values, reference) / std::sqrt(48.0); // 2r + r^2
    FeatureExtractor::reduceDimension(f, 0.99, 48);
    ASSERT_EQ(f.values.cols(), 48);
    // A flat spectrum has no well-defined leading subspace, so compare energies, not spans: any
    // 48 of these 200 directions hold ~24% of it, the dropped 152 the rest.
    EXPECT_NEAR(f.values.squaredNorm(), reference.squaredNorm(), (1e-6 + rounding) * reference.squaredNorm());
    EXPECT_LT(rounding, 0.1);
}

TEST(FeatureExtractorReduceDimension, KeepsExactlyThePlantedAxes)
{
    Eigen::VectorXd spread = Eigen::VectorXd::Constant(160, 1e-3);
    spread.head(5).setConstant(1.0);
    FeatureMatrix f = plantedData(400, spread, 3);
    const Eigen::MatrixXd reference = denseReference(f.values, 0.99, 48);
    const double bound = subspaceBound(f.values, 5, true) + floatProjectionBound(f.values, reference);
    FeatureExtractor::reduceDimension(f, 0.99, 48);
    EXPECT_EQ(f.values.cols(), 5);
    EXPECT_LT(bound, 1e-3); // a wrong axis would be off by ~1
    EXPECT_LT(gramDifference(f.values, reference), 1e-9 + bound);
}

TEST(FeatureExtractorReduceDimension, FewColumnsUseTheDenseSolver)
{
    Eigen::VectorXd spread(12);
    for (int c = 0; c < 12; ++c)
        spread[c] = 1.0 / (1.0 + c);
    FeatureMatrix f = plantedData(200, spread, 5);
    const Eigen::MatrixXd reference = denseReference(f.values, 0.9, 64);
    const double bound = subspaceBound(f.values, int(reference.cols()), false) + floatProjectionBound(f.values, reference);
    FeatureExtractor::reduceDimension(f, 0.9, 64);
    ASSERT_EQ(f.values.cols(), reference.cols());
    EXPECT_LT(bound, 1e-2); // a clear gap: the bound still tells a wrong axis (~0.05) apart
    EXPECT_LT(gramDifference(f.values, reference), 1e-12 + bound);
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

TEST(FeatureExtractorReduceDimension, GivenStorageGivesTheSameProjection)
{
    // The windowed set hands the projection memory allocated ahead of its scratch: wider than
    // needed (shrunk to the kept columns), too narrow or of another height (ignored).
    Eigen::VectorXd spread(60);
    for (int c = 0; c < 60; ++c)
        spread[c] = std::exp(-0.08 * c);
    const FeatureMatrix f = plantedData(700, spread, 21);
    MatrixCentredRows rows(f.values);
    const std::optional<Eigen::MatrixXd> fresh = projectOnPrincipalAxes(rows, 0.99, 48);
    ASSERT_TRUE(fresh.has_value());
    ASSERT_GT(fresh->cols(), 2);
    ASSERT_LT(fresh->cols(), 48);
    for (const auto& [height, width] : {std::pair{700, 48}, std::pair{700, int(fresh->cols())}, std::pair{700, 2},
                                        std::pair{699, 48}}) {
        Eigen::MatrixXd storage = Eigen::MatrixXd::Constant(height, width, 7.0);
        const std::optional<Eigen::MatrixXd> given = projectOnPrincipalAxes(rows, 0.99, 48, std::move(storage));
        ASSERT_TRUE(given.has_value());
        EXPECT_EQ(*given, *fresh) << height << " x " << width;
    }
}

TEST(FeatureExtractorWindowedSets, EachSetIsTheOneExtractGivesForItsOptions)
{
    // The engine's two windowed sets (1 s and 0.5 s windows, projected) from one pass of
    // kinematics, and an unprojected one: the same bits as made one at a time.
    const Clip clip = makeDemoClip();
    FeatureOptions coarse, fine, whole;
    coarse.reducedEnergy = fine.reducedEnergy = 0.99;
    coarse.maxReducedDimension = fine.maxReducedDimension = 48;
    fine.windowSeconds = 0.5;
    whole.windowSeconds = 2.0;
    const std::vector<FeatureMatrix> sets = FeatureExtractor::extractWindowed(clip, {coarse, fine, whole});
    ASSERT_EQ(sets.size(), 3u);
    for (std::size_t s = 0; s < sets.size(); ++s) {
        SCOPED_TRACE(::testing::Message() << "set " << s);
        const FeatureMatrix alone = FeatureExtractor::extract(clip, FeatureSet::Windowed, s == 0 ? coarse : s == 1 ? fine : whole);
        EXPECT_EQ(sets[s].values, alone.values);
        EXPECT_EQ(sets[s].names, alone.names);
        EXPECT_EQ(sets[s].fps, alone.fps);
        EXPECT_EQ(sets[s].sourceRows, alone.sourceRows);
    }
    EXPECT_LE(sets[0].values.cols(), 48);
    EXPECT_GT(sets[2].values.cols(), 48) << "unprojected: every varying mean and spread";
    EXPECT_NE(sets[0].values, sets[1].values);
}

TEST(FeatureExtractorWindowedSets, RefusesSetsOfDifferentWorkingRates)
{
    const Clip clip = makeDemoClip();
    FeatureOptions a, b;
    b.workingFps = 60.0;
    EXPECT_THROW(FeatureExtractor::extractWindowed(clip, {a, b}), std::invalid_argument);
    EXPECT_TRUE(FeatureExtractor::extractWindowed(clip, {}).empty());
    b.workingFps = 0.0;
    EXPECT_THROW(FeatureExtractor::extractWindowed(clip, {b}), std::invalid_argument);
}

/// Brute-force windowed features of `base`: mean and population spread of each column over
/// the frames within `half` of each frame (clipped at the ends), each half z-scored and scaled
/// to unit total variance, constant columns dropped; names "mean x" then "std x".
FeatureMatrix bruteForceWindowed(const FeatureMatrix& base, int half)
{
    const Eigen::Index n = base.values.rows(), d = base.values.cols();
    Eigen::MatrixXd raw(n, 2 * d);
    for (Eigen::Index c = 0; c < d; ++c)
        for (Eigen::Index i = 0; i < n; ++i) {
            const Eigen::Index a = std::max<Eigen::Index>(0, i - half), b = std::min<Eigen::Index>(n - 1, i + half);
            const auto window = base.values.col(c).segment(a, b - a + 1).array();
            const double mean = window.mean();
            raw(i, c) = mean;
            raw(i, d + c) = std::sqrt((window - mean).square().mean());
        }
    FeatureMatrix out;
    for (int block = 0; block < 2; ++block) {
        std::vector<Eigen::VectorXd> kept;
        for (Eigen::Index c = 0; c < d; ++c) {
            Eigen::VectorXd column = raw.col(block * d + c);
            column.array() -= column.mean();
            const double sd = std::sqrt(column.squaredNorm() / double(n));
            if (sd > 1e-9) {
                kept.push_back(column / sd);
                out.names.push_back((block == 0 ? "mean " : "std ") + base.names[std::size_t(c)]);
            }
        }
        const Eigen::Index at = out.values.cols();
        out.values.conservativeResize(n, at + Eigen::Index(kept.size()));
        for (std::size_t k = 0; k < kept.size(); ++k)
            out.values.col(at + Eigen::Index(k)) = kept[k] / std::sqrt(double(kept.size()));
    }
    return out;
}

TEST(FeatureExtractorWindowed, EqualsABruteForceWindowOnTheDemoClip)
{
    const Clip clip = makeDemoClip();
    for (double fps : {30.0, 120.0}) {
        FeatureOptions options;
        options.workingFps = fps;
        options.windowSeconds = 2.0;
        const FeatureMatrix base = FeatureExtractor::extract(clip, FeatureSet::JointAngles, options);
        const FeatureMatrix windowed = FeatureExtractor::extract(clip, FeatureSet::Windowed, options);
        const FeatureMatrix reference = bruteForceWindowed(base, int(std::lround(0.5 * 2.0 * fps)));
        SCOPED_TRACE(fps);
        ASSERT_EQ(windowed.values.rows(), base.values.rows());
        ASSERT_EQ(windowed.values.cols(), reference.values.cols());
        EXPECT_EQ(windowed.names, reference.names);
        // Prefix sums against direct sums: rounding only.
        EXPECT_LT((windowed.values - reference.values).cwiseAbs().maxCoeff(), 1e-8);
        EXPECT_EQ(windowed.sourceRows, base.sourceRows);
    }
}

TEST(FeatureExtractorWindowed, ClipShorterThanTheWindowHasOnlyClippedWindows)
{
    // 200 frames at 120 fps, window 2 s (half 120 frames): no frame has a whole window, yet
    // the windows differ (a clip under half the window would give constant, dropped columns).
    Clip clip = makeDemoClip();
    const int keep = 200;
    clip.motion.values.resize(std::size_t(keep) * std::size_t(clip.motion.channelCount));
    FeatureOptions options;
    options.workingFps = 120.0;
    options.windowSeconds = 2.0;
    const FeatureMatrix base = FeatureExtractor::extract(clip, FeatureSet::JointAngles, options);
    const FeatureMatrix windowed = FeatureExtractor::extract(clip, FeatureSet::Windowed, options);
    const FeatureMatrix reference = bruteForceWindowed(base, 120);
    ASSERT_EQ(windowed.values.rows(), keep);
    ASSERT_EQ(windowed.values.cols(), reference.values.cols());
    ASSERT_GT(windowed.values.cols(), 100);
    EXPECT_LT((windowed.values - reference.values).cwiseAbs().maxCoeff(), 1e-8);
}

TEST(FeatureExtractorJointAngles, EachBlockHasUnitTotalVarianceAndNoConstantColumn)
{
    const Clip clip = makeDemoClip();
    const FeatureMatrix f = FeatureExtractor::extract(clip, FeatureSet::JointAngles);
    ASSERT_EQ(f.names.size(), std::size_t(f.values.cols()));
    double angles = 0.0, attitude = 0.0, velocity = 0.0;
    const double n = double(f.values.rows());
    for (Eigen::Index c = 0; c < f.values.cols(); ++c) {
        const auto column = f.values.col(c).array();
        EXPECT_NEAR(column.mean(), 0.0, 1e-9) << f.names[std::size_t(c)]; // mean removal rounding, scaled by 1 / spread
        const double variance = (column - column.mean()).square().sum() / n;
        EXPECT_GT(variance, 0.0) << f.names[std::size_t(c)] << " is constant but was kept";
        const std::string& name = f.names[std::size_t(c)];
        (name.find(".L") != std::string::npos ? angles
         : name.rfind("root up", 0) == 0 || name.rfind("root fwd", 0) == 0 || name == "root height" ? attitude
                                                                                                   : velocity) += variance;
    }
    EXPECT_NEAR(angles, 1.0, 1e-9);
    EXPECT_NEAR(attitude, 1.0, 1e-9);
    EXPECT_NEAR(velocity, 1.0, 1e-9);
}

} // namespace
} // namespace motioncuts
