// SPDX-License-Identifier: MIT
#include "core/eval/splice_builder.h"

#include "core/skeleton/forward_kinematics.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/mat3x3.hpp>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <numbers>
#include <optional>
#include <stdexcept>

namespace motioncuts {

namespace {

/// Where the root's channels are in a frame, and how its rotation is built.
struct RootLayout {
    std::array<int, 3> translation{-1, -1, -1}; ///< channel of TX, TY, TZ (-1: absent)
    std::array<int, 3> rotationChannel{-1, -1, -1}; ///< channels of the rotation dofs, in dof order
    AxisOrder rotationAxes{0, 1, 2};                ///< axis of each rotation dof, in dof order
    int rotationCount = 0;
    glm::dmat3 c{1.0}, cInverse{1.0};               ///< `:root orientation` frame
    glm::dvec3 offset{0.0};                         ///< `:root position`, file units

    bool canRotate() const
    {
        return rotationCount == 3 && rotationAxes[0] != rotationAxes[1] && rotationAxes[1] != rotationAxes[2]
            && rotationAxes[0] != rotationAxes[2];
    }
};

RootLayout rootLayout(const Skeleton& skeleton)
{
    // The clip's root (Skeleton::rootJoint), its channels as indices into a motion row and its
    // rotations in the order they act (a BVH lists the last-acting one first).
    RootLayout layout;
    const Joint& root = skeleton.joints.at(size_t(skeleton.rootJoint));
    const int base = skeleton.channelOffsets()[size_t(skeleton.rootJoint)];
    std::vector<std::pair<int, int>> rotations; // (channel, axis)
    for (size_t d = 0; d < root.channels.size(); ++d) {
        const Channel ch = root.channels[d];
        if (isTranslation(ch))
            layout.translation[size_t(int(ch) - int(Channel::TX))] = base + int(d);
        else if (isRotation(ch))
            rotations.emplace_back(base + int(d), int(ch) - int(Channel::RX));
    }
    if (!root.firstListedRotationFirst)
        std::reverse(rotations.begin(), rotations.end());
    for (const auto& [channel, axis] : rotations) {
        if (layout.rotationCount == 3)
            break;
        layout.rotationChannel[size_t(layout.rotationCount)] = channel;
        layout.rotationAxes[size_t(layout.rotationCount)] = axis;
        ++layout.rotationCount;
    }
    layout.c = root.restAxes;
    layout.cInverse = glm::transpose(layout.c);
    layout.offset = root.offset;
    return layout;
}

/// Root motion rotation M from a frame (radians applied in dof order).
glm::dmat3 rootMotion(const RootLayout& layout, const double* frame, double toRadians)
{
    glm::dvec3 a(0.0);
    for (int i = 0; i < 3; ++i)
        a[layout.rotationAxes[size_t(i)]] = frame[layout.rotationChannel[size_t(i)]] * toRadians;
    return ForwardKinematics::eulerToMatrix(a, layout.rotationAxes);
}

/// Heading (yaw about world Y, radians) of the root's world rotation G = C M C^-1.
double headingOf(const RootLayout& layout, const glm::dmat3& m)
{
    const glm::dvec3 forward = layout.c * m * layout.cInverse * glm::dvec3(0.0, 0.0, 1.0);
    return std::atan2(forward.x, forward.z);
}

/// Writes M = R_c(g) R_b(b) R_a(a) (axes in dof order a, b, c) back into the frame's rotation
/// channels, choosing of the two Euler solutions, each wrapped by whole turns, the one nearest
/// `previous` (a frame whose channels hold the angles to stay close to), so the channels do
/// not jump where the rotation does not.
void writeRootMotion(const RootLayout& layout, const glm::dmat3& m, double toRadians, const double* previous,
                     double* frame)
{
    const int a = layout.rotationAxes[0], b = layout.rotationAxes[1], c = layout.rotationAxes[2];
    const double s = ((b - a + 3) % 3 == 1) ? 1.0 : -1.0; // even permutation of XYZ
    auto at = [&m](int row, int col) { return m[col][row]; }; // glm is column-major
    const double beta = std::asin(std::clamp(-s * at(c, a), -1.0, 1.0));
    const double alpha = std::atan2(s * at(c, b), at(c, c));
    const double gamma = std::atan2(s * at(b, a), at(a, a));
    const double pi = std::numbers::pi;
    const std::array<std::array<double, 3>, 2> solutions{{{alpha, beta, gamma}, {alpha + pi, pi - beta, gamma + pi}}};
    const double turn = 2.0 * pi;
    double bestCost = INFINITY;
    std::array<double, 3> best{};
    for (const auto& solution : solutions) {
        std::array<double, 3> wrapped{};
        double cost = 0.0;
        for (int i = 0; i < 3; ++i) {
            const double reference = previous[layout.rotationChannel[size_t(i)]] * toRadians;
            wrapped[size_t(i)] = reference + std::remainder(solution[size_t(i)] - reference, turn);
            cost += std::abs(wrapped[size_t(i)] - reference);
        }
        if (cost < bestCost) {
            bestCost = cost;
            best = wrapped;
        }
    }
    for (int i = 0; i < 3; ++i)
        frame[layout.rotationChannel[size_t(i)]] = best[size_t(i)] / toRadians;
}

double smoothstep(double t) { return t * t * (3.0 - 2.0 * t); }

} // namespace

GroundTruth Splice::groundTruth() const
{
    GroundTruth truth;
    truth.trial = "splice";
    for (size_t i = 0; i < partNames.size(); ++i)
        truth.trial += (i ? "+" : ":") + partNames[i];
    truth.fps = clip.motion.fps;
    truth.frameCount = clip.motion.frameCount();
    const int first = clip.motion.firstFrame;
    int start = first;
    for (size_t i = 0; i <= cutFrames.size(); ++i) {
        const int end = i < cutFrames.size() ? cutFrames[i] : first + truth.frameCount;
        truth.segments.push_back({start, end - 1, i < partNames.size() ? partNames[i] : std::string()});
        if (i < cutFrames.size())
            truth.cuts.push_back({cutFrames[i], cutFrames[i], cutFrames[i]});
        start = end;
    }
    return truth;
}

Splice SpliceBuilder::build(const std::vector<Clip>& clips, const SpliceOptions& options)
{
    if (clips.empty())
        throw std::invalid_argument("a splice needs at least one clip");
    if (!(options.crossFadeSeconds >= 0.0) || !std::isfinite(options.crossFadeSeconds))
        throw std::invalid_argument("cross-fade must be a non-negative number of seconds");
    const Clip& first = clips.front();
    const Motion& m0 = first.motion;
    const int channels = m0.channelCount;
    for (const Clip& clip : clips) {
        if (clip.motion.channelCount != channels || clip.motion.channelCount != first.skeleton.channelCount())
            throw std::invalid_argument("spliced clips must share one skeleton (channel counts differ: " + clip.motionPath + ")");
        if (clip.motion.fps != m0.fps || clip.motion.anglesInDegrees != m0.anglesInDegrees)
            throw std::invalid_argument("spliced clips must share frame rate and angle unit: " + clip.motionPath);
    }
    const int fade = int(std::lround(options.crossFadeSeconds * m0.fps));
    for (const Clip& clip : clips)
        if (clip.motion.frameCount() <= 2 * fade + 1)
            throw std::invalid_argument("clip " + clip.motionPath + " is too short for a " + std::to_string(options.crossFadeSeconds)
                                        + " s cross-fade at both ends");

    const double toRadians = m0.anglesInDegrees ? std::numbers::pi / 180.0 : 1.0;
    const double turn = m0.anglesInDegrees ? 360.0 : 2.0 * std::numbers::pi;
    const RootLayout root = rootLayout(first.skeleton);
    const std::vector<int> offsets = first.skeleton.channelOffsets();
    // Rotation channels of the joints other than the root (blended along the shortest angle).
    std::vector<bool> isAngle(size_t(channels), false);
    for (size_t joint = 0; joint < first.skeleton.joints.size(); ++joint)
        if (int(joint) != first.skeleton.rootJoint)
            for (size_t d = 0; d < first.skeleton.joints[joint].channels.size(); ++d)
                if (isRotation(first.skeleton.joints[joint].channels[d]))
                    isAngle[size_t(offsets[joint]) + d] = true;
    const bool rotate = options.alignRoot && root.canRotate();
    const bool translate = options.alignRoot && root.translation[0] >= 0 && root.translation[2] >= 0;

    Splice splice;
    splice.clip.skeleton = first.skeleton;
    splice.clip.skeletonPath = first.skeletonPath;
    splice.clip.format = first.format;
    splice.clip.motion.firstFrame = 1;
    splice.clip.motion.fps = m0.fps;
    splice.clip.motion.anglesInDegrees = m0.anglesInDegrees;
    splice.clip.motion.channelCount = channels;
    std::vector<double>& out = splice.clip.motion.values;
    out = m0.values;
    auto stem = [](const Clip& c) { return std::filesystem::path(c.motionPath).stem().string(); };
    splice.partNames.push_back(stem(first));
    splice.partFrameCounts.push_back(m0.frameCount());

    const size_t C = size_t(channels);
    for (size_t part = 1; part < clips.size(); ++part) {
        const Motion& next = clips[part].motion;
        std::vector<double> b = next.values; // the next clip, moved into place
        const int nA = int(out.size() / C), nB = next.frameCount();
        const int overlapStart = nA - fade;
        const int half = fade / 2;
        const int refA = fade > 0 ? overlapStart + half : nA - 1, refB = fade > 0 ? half : 0;
        const double* a0 = out.data() + size_t(refA) * C;
        const double* b0 = b.data() + size_t(refB) * C;

        // Whole turns on the joint angles, so the blend's shortest path ends on B's values.
        for (size_t ch = 0; ch < C; ++ch)
            if (isAngle[ch]) {
                const double shift = turn * std::round((a0[ch] - b0[ch]) / turn);
                if (shift != 0.0)
                    for (int r = 0; r < nB; ++r)
                        b[size_t(r) * C + ch] += shift;
            }

        if (rotate || translate) {
            const double yaw = rotate ? headingOf(root, rootMotion(root, a0, toRadians)) - headingOf(root, rootMotion(root, b0, toRadians)) : 0.0;
            const glm::dmat3 turnY = ForwardKinematics::axisRotation(1, yaw);
            const glm::dmat3 motionTurn = root.cInverse * turnY * root.c; // G' = Ry G  =>  M' = C^-1 Ry C M
            const int tx = root.translation[0], tz = root.translation[2];
            const double ax = translate ? root.offset.x + a0[tx] : 0.0, az = translate ? root.offset.z + a0[tz] : 0.0;
            const double bx = translate ? root.offset.x + b0[tx] : 0.0, bz = translate ? root.offset.z + b0[tz] : 0.0;
            std::vector<double> previous(a0, a0 + C);
            for (int r = 0; r < nB; ++r) {
                double* row = b.data() + size_t(r) * C;
                if (translate) {
                    const glm::dvec3 p = turnY * glm::dvec3(root.offset.x + row[tx] - bx, 0.0, root.offset.z + row[tz] - bz);
                    row[tx] = ax + p.x - root.offset.x;
                    row[tz] = az + p.z - root.offset.z;
                }
                if (rotate) {
                    const glm::dmat3 m = motionTurn * rootMotion(root, row, toRadians);
                    writeRootMotion(root, m, toRadians, previous.data(), row);
                    previous.assign(row, row + C);
                }
            }
        }

        // Cross-fade the overlap: out[overlapStart + k] = blend(A, B', w_k). The root rotation is
        // slerped (a linear mix of Euler angles is wrong between distant representations).
        for (int k = 0; k < fade; ++k) {
            const double w = smoothstep((k + 0.5) / fade);
            double* row = out.data() + size_t(overlapStart + k) * C;
            const double* src = b.data() + size_t(k) * C;
            const glm::dmat3 ma = root.canRotate() ? rootMotion(root, row, toRadians) : glm::dmat3(1.0);
            for (size_t ch = 0; ch < C; ++ch) {
                if (isAngle[ch])
                    row[ch] += w * std::remainder(src[ch] - row[ch], turn);
                else
                    row[ch] += w * (src[ch] - row[ch]);
            }
            if (root.canRotate()) {
                const glm::dquat q = glm::slerp(glm::quat_cast(ma), glm::quat_cast(rootMotion(root, src, toRadians)), w);
                const double* previous = overlapStart + k > 0 ? row - C : row;
                writeRootMotion(root, glm::mat3_cast(q), toRadians, previous, row);
            }
        }
        out.resize(size_t(overlapStart + nB) * C);
        std::copy(b.begin() + std::ptrdiff_t(fade) * std::ptrdiff_t(C), b.end(), out.begin() + std::ptrdiff_t(nA) * std::ptrdiff_t(C));
        // Keep the root's Euler channels continuous across the junction (same rotations).
        if (root.canRotate())
            for (int r = std::max(1, overlapStart); r < overlapStart + nB; ++r) {
                double* row = out.data() + size_t(r) * C;
                writeRootMotion(root, rootMotion(root, row, toRadians), toRadians, row - C, row);
            }
        splice.partNames.push_back(stem(clips[part]));
        splice.partFrameCounts.push_back(nB);
        splice.cutFrames.push_back(1 + (fade > 0 ? overlapStart + half : nA));
    }
    splice.clip.motionPath = "splice";
    return splice;
}

} // namespace motioncuts
