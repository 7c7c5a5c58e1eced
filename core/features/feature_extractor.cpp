// SPDX-License-Identifier: MIT
#include "core/features/feature_extractor.h"

#include "core/features/quaternion_features.h"
#include "core/skeleton/forward_kinematics.h"

#include <Eigen/Eigenvalues>
#include <Spectra/MatOp/DenseSymMatProd.h>
#include <Spectra/SymEigsSolver.h>
#include <glm/gtc/matrix_transform.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

void checkCancelled(const ProgressCallback& progress, double fraction)
{
    if (!reportProgress(progress, fraction))
        throw OperationCancelled{};
}

constexpr double kConstantSpread = 1e-9; // standardiseColumns' default epsilon

/// In place, columns [first, first + count) of x as one block: each is z-scored and then divided
/// by sqrt(block columns that vary), so the block's total variance is 1. Columns whose spread is
/// below kConstantSpread are marked in `constant` (dropped by dropConstantColumns). The blocks of
/// a feature set share one matrix: no per-block copies, no concatenation.
void normaliseBlock(Eigen::MatrixXd& x, Eigen::Index first, Eigen::Index count, std::vector<char>& constant)
{
    const Eigen::Index n = x.rows();
    std::vector<double> means(static_cast<std::size_t>(count)), spreads(static_cast<std::size_t>(count));
    Eigen::Index varying = 0;
    for (Eigen::Index c = 0; c < count; ++c) {
        const auto column = x.col(first + c);
        const double mean = column.mean();
        const double sd = std::sqrt((column.array() - mean).square().sum() / double(n));
        means[std::size_t(c)] = mean;
        spreads[std::size_t(c)] = sd;
        const bool flat = !(sd > kConstantSpread);
        constant[std::size_t(first + c)] = flat;
        varying += flat ? 0 : 1;
    }
    const double blockScale = varying > 0 ? 1.0 / std::sqrt(double(varying)) : 1.0;
    for (Eigen::Index c = 0; c < count; ++c)
        if (!constant[std::size_t(first + c)])
            x.col(first + c) = (x.col(first + c).array() - means[std::size_t(c)]) * (blockScale / spreads[std::size_t(c)]);
}

/// Removes the columns marked constant (and their names), moving the others left in place.
void dropConstantColumns(FeatureMatrix& f, const std::vector<char>& constant)
{
    Eigen::Index kept = 0;
    std::vector<std::string> names;
    for (Eigen::Index c = 0; c < f.values.cols(); ++c) {
        if (constant[std::size_t(c)])
            continue;
        if (kept != c)
            f.values.col(kept) = f.values.col(c);
        names.push_back(std::move(f.names[std::size_t(c)]));
        ++kept;
    }
    if (kept != f.values.cols())
        f.values.conservativeResize(Eigen::NoChange, kept);
    f.names = std::move(names);
}

/// Rotation about world Y that turns the root's facing direction onto +Z.
glm::dmat3 headingInverse(const glm::dmat3& rootRotation)
{
    const glm::dvec3 forward = rootRotation * glm::dvec3(0.0, 0.0, 1.0);
    const double yaw = std::atan2(forward.x, forward.z);
    const double c = std::cos(-yaw), s = std::sin(-yaw);
    // Column-major: rotation by -yaw about Y.
    return glm::dmat3(glm::dvec3(c, 0.0, -s), glm::dvec3(0.0, 1.0, 0.0), glm::dvec3(s, 0.0, c));
}

double yawOf(const glm::dmat3& rootRotation)
{
    const glm::dvec3 forward = rootRotation * glm::dvec3(0.0, 0.0, 1.0);
    return std::atan2(forward.x, forward.z);
}

/// Every joint but the root: their tips are the points the features follow.
std::vector<int> nonRootJoints(const Skeleton& skeleton)
{
    std::vector<int> joints;
    for (int j = 0; j < int(skeleton.joints.size()); ++j)
        if (j != skeleton.rootJoint)
            joints.push_back(j);
    return joints;
}

struct PoseSamples {
    std::vector<glm::dvec3> positions; // rows x joints, metres: each joint's tip
    std::vector<glm::dvec3> rootPositions; // the root joint's origin, per row
    std::vector<glm::dmat3> rootRotations;
    int joints = 0;
};

/// Joint tips, the root's origin and its rotation at `rows`. With `rotated`, also each of those
/// joints' local rotation L_j = G_parent^T G_j, its nine entries written into columns
/// [9k, 9k + 9) of `angles` for the k-th joint (entry (r, c) at 9k + 3c + r): the rotation
/// itself, whatever the file's Euler order or rest axes.
PoseSamples samplePoses(const Clip& clip, const std::vector<int>& rows, const ProgressCallback& progress,
                        const std::vector<int>& rotated = {}, Eigen::MatrixXd* angles = nullptr)
{
    const ForwardKinematics fk(clip.skeleton);
    PoseSamples poses;
    poses.joints = int(clip.skeleton.joints.size());
    const size_t channels = size_t(fk.channelCount());
    poses.positions.resize(rows.size() * size_t(poses.joints));
    poses.rootPositions.resize(rows.size());
    poses.rootRotations.resize(rows.size());
    std::vector<glm::dvec3> origins(size_t(poses.joints));
    std::vector<glm::dmat3> world(angles ? size_t(poses.joints) : 0);
    std::vector<double> sines(channels, 0.0), cosines(channels, 1.0);
    const size_t root = size_t(clip.skeleton.rootJoint);
    for (size_t i = 0; i < rows.size(); ++i) {
        if (i % 256 == 0)
            checkCancelled(progress, 0.5 * double(i) / double(rows.size()));
        const auto frame = clip.motion.frame(rows[i]);
        fk.sinCos(frame, clip.motion.anglesInDegrees, sines, cosines);
        fk.computeFrame(frame, sines, cosines,
                        std::span<glm::dvec3>(poses.positions.data() + i * size_t(poses.joints), size_t(poses.joints)),
                        world, origins);
        poses.rootPositions[i] = origins[root];
        poses.rootRotations[i] = fk.rootRotation(sines, cosines);
        for (size_t k = 0; angles && k < rotated.size(); ++k) {
            const Joint& joint = clip.skeleton.joints[size_t(rotated[k])];
            const glm::dmat3 local = glm::transpose(world[size_t(joint.parent)]) * world[size_t(rotated[k])];
            for (int c = 0; c < 3; ++c)
                for (int r = 0; r < 3; ++r)
                    (*angles)(Eigen::Index(i), Eigen::Index(9 * k + 3 * size_t(c) + size_t(r))) = local[c][r];
        }
    }
    return poses;
}

FeatureMatrix rootDistances(const Clip& clip, const std::vector<int>& rows, const ProgressCallback& progress)
{
    const PoseSamples poses = samplePoses(clip, rows, progress);
    const int n = int(rows.size());
    const int joints = poses.joints;
    const std::vector<int> others = nonRootJoints(clip.skeleton);
    FeatureMatrix f;
    f.values.resize(n, Eigen::Index(others.size()));
    for (int i = 0; i < n; ++i) {
        const glm::dvec3* p = poses.positions.data() + size_t(i) * size_t(joints);
        for (size_t k = 0; k < others.size(); ++k)
            f.values(i, Eigen::Index(k)) = glm::length(p[others[k]] - poses.rootPositions[size_t(i)]);
    }
    for (int j : others)
        f.names.push_back("dist_" + clip.skeleton.joints[size_t(j)].name);
    return f;
}

FeatureMatrix jointAngles(const Clip& clip, const std::vector<int>& rows, double fps, const ProgressCallback& progress)
{
    const Skeleton& skeleton = clip.skeleton;
    const int n = int(rows.size());

    // Three blocks side by side in one matrix: rotations | attitude | velocities.
    FeatureMatrix out;
    std::vector<int> rotated; // joints below the root with rotation channels
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
        const Joint& joint = skeleton.joints[j];
        if (skeleton.isRootChain(int(j)) || std::none_of(joint.channels.begin(), joint.channels.end(), isRotation))
            continue; // the root's attitude is block 2
        rotated.push_back(int(j));
        for (const char* entry : {"00", "10", "20", "01", "11", "21", "02", "12", "22"})
            out.names.push_back(joint.name + ".L" + entry);
    }
    const Eigen::Index angleColumns = Eigen::Index(9 * rotated.size());
    constexpr Eigen::Index attitudeColumns = 7;
    const std::vector<int> others = nonRootJoints(skeleton);
    const Eigen::Index velocityColumns = Eigen::Index(3 * others.size() + 4);
    out.values.resize(n, angleColumns + attitudeColumns + velocityColumns);
    // Block 1: each joint's local rotation matrix, filled by the kinematics pass.
    const PoseSamples poses = samplePoses(clip, rows, progress, rotated, &out.values);
    const int joints = poses.joints;

    // Block 2: root attitude in the heading frame and root height.
    out.names.insert(out.names.end(), {"root up.x", "root up.y", "root up.z", "root fwd.x", "root fwd.y", "root fwd.z", "root height"});
    auto attitude = out.values.middleCols(angleColumns, attitudeColumns);
    std::vector<glm::dmat3> inverseHeading(static_cast<size_t>(n));
    for (int i = 0; i < n; ++i) {
        inverseHeading[size_t(i)] = headingInverse(poses.rootRotations[size_t(i)]);
        const glm::dmat3 local = inverseHeading[size_t(i)] * poses.rootRotations[size_t(i)];
        const glm::dvec3 up = local * glm::dvec3(0, 1, 0);
        const glm::dvec3 fwd = local * glm::dvec3(0, 0, 1);
        attitude.row(i) << up.x, up.y, up.z, fwd.x, fwd.y, fwd.z, poses.rootPositions[size_t(i)].y;
    }

    // Block 3: velocities in the heading frame, central differences at the working rate
    // (one-sided at the ends).
    auto velocity = out.values.rightCols(velocityColumns);
    for (int j : others)
        for (const char* axis : {"x", "y", "z"})
            out.names.push_back("vel " + skeleton.joints[size_t(j)].name + "." + axis);
    out.names.insert(out.names.end(), {"root vel.x", "root vel.y", "root vel.z", "yaw rate"});
    auto relative = [&](int i, int j) {
        const glm::dvec3* p = poses.positions.data() + size_t(i) * size_t(joints);
        return inverseHeading[size_t(i)] * (p[j] - poses.rootPositions[size_t(i)]);
    };
    for (int i = 0; i < n; ++i) {
        const int a = std::max(0, i - 1), b = std::min(n - 1, i + 1);
        const double dt = b > a ? double(b - a) / fps : 1.0;
        for (size_t k = 0; k < others.size(); ++k) {
            const glm::dvec3 v = (relative(b, others[k]) - relative(a, others[k])) / dt;
            velocity.row(i).segment(3 * Eigen::Index(k), 3) << v.x, v.y, v.z;
        }
        const glm::dvec3 rootDelta = poses.rootPositions[size_t(b)] - poses.rootPositions[size_t(a)];
        const glm::dvec3 rootVelocity = inverseHeading[size_t(i)] * rootDelta / dt;
        double dyaw = yawOf(poses.rootRotations[size_t(b)]) - yawOf(poses.rootRotations[size_t(a)]);
        dyaw = std::remainder(dyaw, 2.0 * std::numbers::pi);
        velocity.row(i).tail(4) << rootVelocity.x, rootVelocity.y, rootVelocity.z, dyaw / dt;
    }

    std::vector<char> constant(std::size_t(out.values.cols()), 0);
    normaliseBlock(out.values, 0, angleColumns, constant);
    normaliseBlock(out.values, angleColumns, attitudeColumns, constant);
    normaliseBlock(out.values, angleColumns + attitudeColumns, velocityColumns, constant);
    dropConstantColumns(out, constant);
    return out;
}

/// Mean and standard deviation of every column over a centred window (clipped at the ends),
/// from prefix sums: O(n * d) whatever the window. Column by column: the matrices are
/// column-major, and one column's prefix sums fit in cache. Means in the left half of the
/// result, spreads in the right, each half normalised as one block.
FeatureMatrix windowed(const FeatureMatrix& base, double fps, double windowSeconds)
{
    const Eigen::Index n = base.values.rows(), d = base.values.cols();
    const int half = std::max(1, int(std::lround(0.5 * windowSeconds * fps)));
    FeatureMatrix out;
    out.values.resize(n, 2 * d);
    std::vector<double> sum(std::size_t(n) + 1, 0.0), sumSq(std::size_t(n) + 1, 0.0);
    for (Eigen::Index c = 0; c < d; ++c) {
        const double* x = base.values.col(c).data();
        for (Eigen::Index i = 0; i < n; ++i) {
            sum[std::size_t(i) + 1] = sum[std::size_t(i)] + x[i];
            sumSq[std::size_t(i) + 1] = sumSq[std::size_t(i)] + x[i] * x[i];
        }
        double* m = out.values.col(c).data();
        double* sd = out.values.col(d + c).data();
        const auto clipped = [&](Eigen::Index i) {
            const std::size_t a = std::size_t(std::max<Eigen::Index>(0, i - half));
            const std::size_t b = std::size_t(std::min<Eigen::Index>(n, i + half + 1));
            const double count = double(b - a);
            const double mi = (sum[b] - sum[a]) / count;
            const double m2 = (sumSq[b] - sumSq[a]) / count;
            m[i] = mi;
            sd[i] = std::sqrt(std::max(m2 - mi * mi, 0.0));
        };
        // Frames whose window is whole, [half, n - half), as array expressions: vectorised, with
        // the same IEEE divisions and square roots as `clipped` (whose std::sqrt, errno-setting,
        // GCC does not vectorise: this loop was ~0.75 ms of the 30 fps `segment` process). The
        // clipped ends one by one.
        const Eigen::Index first = std::min<Eigen::Index>(half, n), end = std::max(first, n - half);
        for (Eigen::Index i = 0; i < first; ++i)
            clipped(i);
        if (end > first) {
            const Eigen::Index len = end - first;
            using Segment = Eigen::Map<const Eigen::ArrayXd>;
            const double count = double(2 * half + 1);
            Eigen::Map<Eigen::ArrayXd> mi(m + first, len);
            mi = (Segment(sum.data() + first + half + 1, len) - Segment(sum.data() + first - half, len)) / count;
            const auto m2 = (Segment(sumSq.data() + first + half + 1, len) - Segment(sumSq.data() + first - half, len)) / count;
            Eigen::Map<Eigen::ArrayXd>(sd + first, len) = (m2 - mi * mi).max(0.0).sqrt();
        }
        for (Eigen::Index i = end; i < n; ++i)
            clipped(i);
    }
    out.names.reserve(std::size_t(2 * d));
    for (const std::string& name : base.names)
        out.names.push_back("mean " + name);
    for (const std::string& name : base.names)
        out.names.push_back("std " + name);
    std::vector<char> constant(std::size_t(2 * d), 0);
    normaliseBlock(out.values, 0, d, constant);
    normaliseBlock(out.values, d, d, constant);
    dropConstantColumns(out, constant);
    return out;
}

constexpr float kLanczosTolerance = 1e-5f;

/// The `count` largest eigenpairs of a symmetric matrix, largest first.
struct LeadingEigenpairs {
    Eigen::VectorXd values;
    Eigen::MatrixXd vectors; ///< d x count, orthonormal columns
};

/// Only the lower triangle of `symmetric` is read. When few axes of many are wanted, Lanczos
/// (Spectra) needs about 2 * count products with the matrix instead of a full dense
/// decomposition: on 86_01's 400 windowed columns and 48 axes, ~3 ms instead of ~70 ms. It runs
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
        const Eigen::MatrixXf single = symmetric.cast<float>();
        Spectra::DenseSymMatProd<float, Eigen::Lower> op(single);
        Spectra::SymEigsSolver<Spectra::DenseSymMatProd<float, Eigen::Lower>> lanczos(op, count, ncv);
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

std::vector<int> FeatureExtractor::sampleRows(int frameCount, double sourceFps, double workingFps)
{
    if (!(sourceFps > 0.0) || !(workingFps > 0.0))
        throw std::invalid_argument("frame rates must be positive (source " + std::to_string(sourceFps)
                                    + " fps, working " + std::to_string(workingFps) + " fps)");
    std::vector<int> rows;
    if (frameCount <= 0)
        return rows;
    // A working rate above the source rate would only duplicate frames.
    const double step = std::max(1.0, sourceFps / workingFps);
    rows.reserve(size_t(frameCount / step) + 1);
    for (double t = 0.0; std::lround(t) < frameCount; t += step)
        rows.push_back(int(std::lround(t)));
    return rows;
}

void FeatureExtractor::standardiseColumns(FeatureMatrix& features, double epsilon)
{
    Eigen::MatrixXd& x = features.values;
    const Eigen::Index n = x.rows();
    if (n == 0)
        return;
    std::vector<Eigen::Index> kept;
    for (Eigen::Index c = 0; c < x.cols(); ++c) {
        const double mean = x.col(c).mean();
        x.col(c).array() -= mean;
        const double sd = std::sqrt(x.col(c).squaredNorm() / double(n));
        if (sd > epsilon) {
            x.col(c) /= sd;
            kept.push_back(c);
        }
    }
    if (Eigen::Index(kept.size()) == x.cols())
        return;
    Eigen::MatrixXd reduced(n, Eigen::Index(kept.size()));
    std::vector<std::string> names;
    for (size_t k = 0; k < kept.size(); ++k) {
        reduced.col(Eigen::Index(k)) = x.col(kept[k]);
        if (size_t(kept[k]) < features.names.size())
            names.push_back(features.names[size_t(kept[k])]);
    }
    x = std::move(reduced);
    features.names = std::move(names);
}

void FeatureExtractor::reduceDimension(FeatureMatrix& features, double energy, int maxDimension)
{
    Eigen::MatrixXd& x = features.values;
    if (x.rows() < 2 || x.cols() <= 1 || !(energy > 0.0))
        return;
    const Eigen::RowVectorXd mean = x.colwise().mean();
    // Centred once, in float: the covariance and the projection both read it.
    const Eigen::MatrixXf centred = (x.rowwise() - mean).cast<float>();
    // Covariance is d x d (d <= a few hundred), cheaper than an SVD of the n x d data. It is the
    // sum of float rank updates over blocks of kBlock rows, each added into a double total:
    // float doubles the SIMD width (the whole `segment` process on 86_01: 160 -> 145 ms at
    // 120 fps, 36 -> 31.5 ms at 30 fps), and the blocking keeps float sums to kBlock terms:
    // ||E||_2 <= (gamma_kBlock + 3u) trace(C), u = 2^-24 (derived in feature_extractor_test.cpp;
    // typically ~1e-6 relative). The axes and energy fractions barely move: the chosen dimension
    // and the cuts are unchanged on 86_01/86_09 at 30 and 120 fps and on the demo.
    const Eigen::Index d = x.cols();
    constexpr Eigen::Index kBlock = 256;
    Eigen::MatrixXd covariance = Eigen::MatrixXd::Zero(d, d);
    Eigen::MatrixXf blockCovariance(d, d);
    for (Eigen::Index r0 = 0; r0 < x.rows(); r0 += kBlock) {
        const Eigen::Index rows = std::min(kBlock, x.rows() - r0);
        blockCovariance.setZero();
        blockCovariance.selfadjointView<Eigen::Lower>().rankUpdate(centred.middleRows(r0, rows).transpose());
        covariance.triangularView<Eigen::Lower>() += blockCovariance.cast<double>();
    }
    covariance.triangularView<Eigen::Lower>() *= 1.0 / double(x.rows() - 1);
    // The energy is the trace (the sum of all eigenvalues), so only the leading axes are needed.
    const double total = covariance.trace();
    if (!(total > 0.0))
        return;
    const LeadingEigenpairs eig = leadingEigenpairs(covariance, std::max(1, std::min<int>(maxDimension, int(x.cols()))));
    int keep = 0;
    double acc = 0.0;
    while (keep < int(eig.values.size()) && acc < energy * total)
        acc += std::max(eig.values[keep++], 0.0);
    keep = std::max(keep, 1);
    // The projection in float too: its relative error (~d u) is far below w's float storage.
    x = (centred * eig.vectors.leftCols(keep).cast<float>()).cast<double>();
    features.names.clear();
    for (int k = 0; k < keep; ++k)
        features.names.push_back("pc" + std::to_string(k + 1));
}

FeatureMatrix FeatureExtractor::extract(const Clip& clip, FeatureSet set, const FeatureOptions& options,
                                        const ProgressCallback& progress)
{
    const Motion& motion = clip.motion;
    if (motion.frameCount() == 0 || clip.skeleton.joints.empty())
        throw std::invalid_argument("cannot compute features of an empty clip");
    if (motion.channelCount != clip.skeleton.channelCount())
        throw std::invalid_argument("motion has " + std::to_string(motion.channelCount)
                                    + " channels per frame but the skeleton defines " + std::to_string(clip.skeleton.channelCount()));
    if (!(options.workingFps > 0.0))
        throw std::invalid_argument("working frame rate must be positive, got " + std::to_string(options.workingFps));

    const std::vector<int> rows = sampleRows(motion.frameCount(), motion.fps, options.workingFps);
    // The effective rate: a working rate above the source rate is clamped to it.
    const double fps = motion.fps / std::max(1.0, motion.fps / options.workingFps);
    FeatureMatrix features;
    switch (set) {
    case FeatureSet::RootDistances:
        features = rootDistances(clip, rows, progress);
        if (options.standardise)
            standardiseColumns(features);
        break;
    case FeatureSet::JointAngles:
        features = jointAngles(clip, rows, fps, progress);
        break;
    case FeatureSet::Windowed:
        features = windowed(jointAngles(clip, rows, fps, progress), fps, options.windowSeconds);
        break;
    case FeatureSet::Quaternions:
        features = quaternionFeatures(clip, options.workingFps);
        if (options.standardise)
            standardiseColumns(features);
        break;
    }
    checkCancelled(progress, 0.9);
    if (options.reducedEnergy > 0.0)
        reduceDimension(features, options.reducedEnergy, options.maxReducedDimension);
    features.fps = fps;
    features.sourceRows = rows;
    // Honoured like every other report: a stop asked for here must not let the caller go on
    // into its next stage (the engine would report progress again after being told to stop).
    checkCancelled(progress, 1.0);
    return features;
}

} // namespace motioncuts
