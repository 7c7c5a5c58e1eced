// SPDX-License-Identifier: MIT
#include "core/features/feature_extractor.h"

#include "core/features/principal_axes.h"
#include "core/features/quaternion_features.h"
#include "core/features/windowed_rows.h"
#include "core/skeleton/forward_kinematics.h"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>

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

/// "pc1".."pcK": the names of projected columns.
std::vector<std::string> componentNames(Eigen::Index count)
{
    std::vector<std::string> names;
    for (Eigen::Index k = 0; k < count; ++k)
        names.push_back("pc" + std::to_string(k + 1));
    return names;
}

/// Projects `rows` on their principal axes into `features`; false when there is nothing to reduce.
bool projectInto(FeatureMatrix& features, CentredRows& rows, double energy, int maxDimension)
{
    std::optional<Eigen::MatrixXd> projected = projectOnPrincipalAxes(rows, energy, maxDimension);
    if (!projected)
        return false;
    features.values = std::move(*projected);
    features.names = componentNames(features.values.cols());
    return true;
}

void checkClip(const Clip& clip, const FeatureOptions& options)
{
    const Motion& motion = clip.motion;
    if (motion.frameCount() == 0 || clip.skeleton.joints.empty())
        throw std::invalid_argument("cannot compute features of an empty clip");
    if (motion.channelCount != clip.skeleton.channelCount())
        throw std::invalid_argument("motion has " + std::to_string(motion.channelCount)
                                    + " channels per frame but the skeleton defines " + std::to_string(clip.skeleton.channelCount()));
    if (!(options.workingFps > 0.0))
        throw std::invalid_argument("working frame rate must be positive, got " + std::to_string(options.workingFps));
}

/// The effective working rate: a rate above the source's is clamped to it.
double effectiveFps(const Motion& motion, double workingFps) { return motion.fps / std::max(1.0, motion.fps / workingFps); }

/// The memory a windowed set is projected into, made before its base features (see extract).
Eigen::MatrixXd windowedStorage(Eigen::Index rows, const FeatureOptions& options)
{
    Eigen::MatrixXd storage;
    if (options.reducedEnergy > 0.0)
        storage.resize(rows, std::clamp(options.maxReducedDimension, 1, 256));
    return storage;
}

/// FeatureSet::Windowed's values from its base joint angles: projected (into `storage`) when
/// the options ask for it and there is something to reduce, `names` then left empty for the
/// caller to fill once the base is freed; otherwise the whole matrix, with its names.
Eigen::MatrixXd windowedValues(const FeatureMatrix& base, double fps, const FeatureOptions& options,
                               Eigen::MatrixXd storage, std::vector<std::string>& names)
{
    WindowedRows windowed(base.values, base.names, fps, options.windowSeconds);
    if (options.reducedEnergy > 0.0)
        if (std::optional<Eigen::MatrixXd> values = projectOnPrincipalAxes(
                windowed, options.reducedEnergy, options.maxReducedDimension, std::move(storage)))
            return std::move(*values);
    names = windowed.names();
    return windowed.materialise();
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
    MatrixCentredRows rows(features.values);
    projectInto(features, rows, energy, maxDimension);
}

FeatureMatrix FeatureExtractor::extract(const Clip& clip, FeatureSet set, const FeatureOptions& options,
                                        const ProgressCallback& progress)
{
    checkClip(clip, options);
    const Motion& motion = clip.motion;
    const std::vector<int> rows = sampleRows(motion.frameCount(), motion.fps, options.workingFps);
    const double fps = effectiveFps(motion, options.workingFps);
    FeatureMatrix features;
    bool reduced = false; // the windowed set is projected as it is made
    switch (set) {
    case FeatureSet::RootDistances:
        features = rootDistances(clip, rows, progress);
        if (options.standardise)
            standardiseColumns(features);
        break;
    case FeatureSet::JointAngles:
        features = jointAngles(clip, rows, fps, progress);
        break;
    case FeatureSet::Windowed: {
        // The result's memory first, below the base features and the kinematics' scratch, and
        // nothing else that outlives them made while they live: freed, theirs then joins the
        // heap's free top, which a one-shot run's W grows into (at an hour of capture 0.26 GB
        // that stayed resident beside W, held below the 2 KB of the result's column names).
        // Untouched columns cost no memory; a cap above 256 columns falls back to a fresh
        // allocation.
        Eigen::MatrixXd storage = windowedStorage(Eigen::Index(rows.size()), options);
        {
            const FeatureMatrix base = jointAngles(clip, rows, fps, progress);
            checkCancelled(progress, 0.9);
            features.values = windowedValues(base, fps, options, std::move(storage), features.names);
        }
        if (features.names.empty())
            features.names = componentNames(features.values.cols());
        reduced = true;
        break;
    }
    case FeatureSet::Quaternions:
        features = quaternionFeatures(clip, options.workingFps);
        if (options.standardise)
            standardiseColumns(features);
        break;
    }
    checkCancelled(progress, 0.9);
    if (options.reducedEnergy > 0.0 && !reduced)
        reduceDimension(features, options.reducedEnergy, options.maxReducedDimension);
    features.fps = fps;
    features.sourceRows = rows;
    // Honoured like every other report: a stop asked for here must not let the caller go on
    // into its next stage (the engine would report progress again after being told to stop).
    checkCancelled(progress, 1.0);
    return features;
}

std::vector<FeatureMatrix> FeatureExtractor::extractWindowed(const Clip& clip, const std::vector<FeatureOptions>& sets,
                                                            const ProgressCallback& progress)
{
    if (sets.empty())
        return {};
    for (const FeatureOptions& options : sets) {
        checkClip(clip, options);
        if (options.workingFps != sets.front().workingFps)
            throw std::invalid_argument("extractWindowed: every set must have the same working rate");
    }
    const Motion& motion = clip.motion;
    const std::vector<int> rows = sampleRows(motion.frameCount(), motion.fps, sets.front().workingFps);
    const double fps = effectiveFps(motion, sets.front().workingFps);
    // As extract: every result's memory before the base, nothing that outlives it made while it lives.
    std::vector<FeatureMatrix> out(sets.size());
    std::vector<Eigen::MatrixXd> storage;
    for (const FeatureOptions& options : sets)
        storage.push_back(windowedStorage(Eigen::Index(rows.size()), options));
    {
        const FeatureMatrix base = jointAngles(clip, rows, fps, progress); // reports up to 0.5
        for (std::size_t s = 0; s < sets.size(); ++s) {
            checkCancelled(progress, 0.5 + 0.4 * double(s) / double(sets.size()));
            out[s].values = windowedValues(base, fps, sets[s], std::move(storage[s]), out[s].names);
        }
    }
    for (FeatureMatrix& features : out) {
        if (features.names.empty())
            features.names = componentNames(features.values.cols());
        features.fps = fps;
        features.sourceRows = rows;
    }
    checkCancelled(progress, 1.0);
    return out;
}

} // namespace motioncuts
