// SPDX-License-Identifier: MIT
#include "core/skeleton/forward_kinematics.h"

#include <glm/matrix.hpp>

#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {
constexpr double kDegrees = std::numbers::pi / 180.0;
}

glm::dmat3 ForwardKinematics::axisRotation(int axis, double radians)
{
    const double c = std::cos(radians);
    const double s = std::sin(radians);
    glm::dmat3 r(1.0); // GLM is column-major: r[column][row]
    switch (axis) {
    case 0:
        r[1][1] = c, r[2][1] = -s;
        r[1][2] = s, r[2][2] = c;
        break;
    case 1:
        r[0][0] = c, r[2][0] = s;
        r[0][2] = -s, r[2][2] = c;
        break;
    case 2:
        r[0][0] = c, r[1][0] = -s;
        r[0][1] = s, r[1][1] = c;
        break;
    default:
        throw std::invalid_argument("axisRotation: axis must be 0, 1 or 2");
    }
    return r;
}

glm::dmat3 ForwardKinematics::eulerToMatrix(const glm::dvec3& angles, const AxisOrder& order)
{
    glm::dmat3 r(1.0);
    // The first letter is applied first, so it is the rightmost factor.
    for (int axis : order)
        r = axisRotation(axis, angles[axis]) * r;
    return r;
}

ForwardKinematics::ForwardKinematics(const Skeleton& skeleton)
    : m_metresPerUnit(skeleton.metresPerUnit())
{
    if (skeleton.bones.empty())
        throw std::invalid_argument("ForwardKinematics: skeleton has no bones");
    if (skeleton.bones[0].parent != -1)
        throw std::invalid_argument("ForwardKinematics: bones[0] must be the root");
    if (!(skeleton.lengthScale > 0) || !std::isfinite(skeleton.lengthScale))
        throw std::invalid_argument("ForwardKinematics: skeleton length scale must be positive");

    const double axisUnit = skeleton.asfAnglesInDegrees ? kDegrees : 1.0;
    m_rootOffsetMetres = skeleton.rootPosition * m_metresPerUnit;
    m_bones.resize(skeleton.bones.size());
    int channel = 0;
    for (size_t i = 0; i < skeleton.bones.size(); ++i) {
        const Bone& bone = skeleton.bones[i];
        BoneData& data = m_bones[i];
        if (i > 0 && (bone.parent < 0 || size_t(bone.parent) >= i))
            throw std::invalid_argument("ForwardKinematics: bone '" + bone.name
                                        + "' does not come after its parent");
        data.parent = bone.parent;
        const glm::dvec3 axisAngles = i == 0 ? skeleton.rootOrientation : bone.axis;
        const AxisOrder& axisOrder = i == 0 ? skeleton.rootAxisOrder : bone.axisOrder;
        data.c = eulerToMatrix(axisAngles * axisUnit, axisOrder);
        data.cInverse = glm::transpose(data.c); // a rotation's inverse is its transpose
        data.fromParentAxes = i == 0 ? data.c : m_bones[size_t(bone.parent)].cInverse * data.c;
        data.direction = bone.direction;
        data.localDirection = data.cInverse * bone.direction;
        data.lengthMetres = bone.length * m_metresPerUnit;
        for (Channel dof : bone.dofs) {
            switch (dof) {
            case Channel::RX: data.rotationDofs.emplace_back(0, channel); m_rotationChannels.push_back(channel); break;
            case Channel::RY: data.rotationDofs.emplace_back(1, channel); m_rotationChannels.push_back(channel); break;
            case Channel::RZ: data.rotationDofs.emplace_back(2, channel); m_rotationChannels.push_back(channel); break;
            case Channel::TX: data.translationChannels[0] = channel; break;
            case Channel::TY: data.translationChannels[1] = channel; break;
            case Channel::TZ: data.translationChannels[2] = channel; break;
            case Channel::Length: data.lengthChannel = channel; break;
            }
            ++channel;
        }
    }
    m_channelCount = channel;
}

glm::dmat3 ForwardKinematics::localRotation(const BoneData& bone, std::span<const double> channels,
                                            double toRadians) const
{
    if (bone.rotationDofs.empty())
        return glm::dmat3(1.0); // C * I * C^-1
    glm::dmat3 m(1.0);
    for (const auto& [axis, index] : bone.rotationDofs)
        m = axisRotation(axis, channels[size_t(index)] * toRadians) * m;
    return bone.c * m * bone.cInverse;
}

void ForwardKinematics::computeLocalRotations(std::span<const double> channels, bool anglesInDegrees,
                                              std::span<glm::dmat3> localRotations) const
{
    if (channels.size() != size_t(m_channelCount))
        throw std::invalid_argument("ForwardKinematics: frame has " + std::to_string(channels.size())
                                    + " channels, skeleton expects " + std::to_string(m_channelCount));
    if (localRotations.size() != m_bones.size())
        throw std::invalid_argument("ForwardKinematics: output span must hold one entry per bone");
    const double toRadians = anglesInDegrees ? kDegrees : 1.0;
    for (size_t i = 0; i < m_bones.size(); ++i)
        localRotations[i] = localRotation(m_bones[i], channels, toRadians);
}

void ForwardKinematics::sinCos(std::span<const double> channels, bool anglesInDegrees, std::span<double> sines,
                               std::span<double> cosines) const
{
    checkChannels(channels);
    if (sines.size() != channels.size() || cosines.size() != channels.size())
        throw std::invalid_argument("ForwardKinematics: sine and cosine spans must hold one entry per channel");
    const double toRadians = anglesInDegrees ? kDegrees : 1.0;
    for (int index : m_rotationChannels) {
        const double angle = channels[size_t(index)] * toRadians;
        sines[size_t(index)] = std::sin(angle);
        cosines[size_t(index)] = std::cos(angle);
    }
}

void ForwardKinematics::computeFrame(std::span<const double> channels, bool anglesInDegrees,
                                     std::span<glm::dvec3> positions, std::span<glm::dmat3> rotations) const
{
    // Only the rotation channels' entries are written and read.
    thread_local std::vector<double> sines, cosines;
    sines.resize(channels.size());
    cosines.resize(channels.size());
    sinCos(channels, anglesInDegrees, sines, cosines);
    computeFrame(channels, sines, cosines, positions, rotations);
}

void ForwardKinematics::computeFrame(std::span<const double> channels, std::span<const double> sines,
                                     std::span<const double> cosines, std::span<glm::dvec3> positions,
                                     std::span<glm::dmat3> rotations) const
{
    checkChannels(channels);
    if (sines.size() != channels.size() || cosines.size() != channels.size())
        throw std::invalid_argument("ForwardKinematics: sine and cosine spans must hold one entry per channel");
    if (positions.size() != m_bones.size() || (!rotations.empty() && rotations.size() != m_bones.size()))
        throw std::invalid_argument("ForwardKinematics: output spans must hold one entry per bone");

    // In the bones' own axes: with H_b = G_b C_b, G_b = G_p C_b M_b C_b^-1 becomes
    // H_b = H_p (C_p^-1 C_b) M_b, one constant product and M_b's elementary rotations applied
    // to two columns each, and end_b = end_p + H_b (C_b^-1 direction_b) length_b. About half the
    // flops of forming every L_b (86_01, all 4,579 frames: 4.1 instead of 6.8 ms).
    thread_local std::vector<glm::dmat3> scratch;
    scratch.resize(m_bones.size());
    std::span<glm::dmat3> inBoneAxes = scratch;

    const BoneData& root = m_bones[0];
    glm::dvec3 translation(0.0);
    for (int axis = 0; axis < 3; ++axis)
        if (root.translationChannels[axis] >= 0)
            translation[axis] = channels[size_t(root.translationChannels[axis])];
    positions[0] = m_rootOffsetMetres + translation * m_metresPerUnit;
    inBoneAxes[0] = root.fromParentAxes;
    applyMotion(root, sines, cosines, inBoneAxes[0]);
    if (root.lengthMetres > 0)
        positions[0] += inBoneAxes[0] * root.localDirection * root.lengthMetres;

    // Parents precede children (checked in the constructor), so one forward pass suffices.
    for (size_t i = 1; i < m_bones.size(); ++i) {
        const BoneData& bone = m_bones[i];
        inBoneAxes[i] = inBoneAxes[size_t(bone.parent)] * bone.fromParentAxes;
        applyMotion(bone, sines, cosines, inBoneAxes[i]);
        double length = bone.lengthMetres;
        if (bone.lengthChannel >= 0)
            length += channels[size_t(bone.lengthChannel)] * m_metresPerUnit;
        positions[i] = positions[size_t(bone.parent)] + inBoneAxes[i] * (bone.localDirection * length);
    }
    for (size_t i = 0; i < rotations.size(); ++i)
        rotations[i] = inBoneAxes[i] * m_bones[i].cInverse;
}

glm::dmat3 ForwardKinematics::rootRotation(std::span<const double> sines, std::span<const double> cosines) const
{
    if (sines.size() != size_t(m_channelCount) || cosines.size() != size_t(m_channelCount))
        throw std::invalid_argument("ForwardKinematics: sine and cosine spans must hold one entry per channel");
    glm::dmat3 x = m_bones[0].fromParentAxes;
    applyMotion(m_bones[0], sines, cosines, x);
    return x * m_bones[0].cInverse;
}

void ForwardKinematics::checkChannels(std::span<const double> channels) const
{
    if (channels.size() != size_t(m_channelCount))
        throw std::invalid_argument("ForwardKinematics: frame has " + std::to_string(channels.size())
                                    + " channels, skeleton expects " + std::to_string(m_channelCount));
}

void ForwardKinematics::applyMotion(const BoneData& bone, std::span<const double> sines, std::span<const double> cosines,
                                    glm::dmat3& x)
{
    // X * M with M = R_last ... R_first: right-multiply by the last dof's rotation first. A
    // rotation about axis a mixes only the other two columns i, j (cyclic order after a).
    for (auto it = bone.rotationDofs.rbegin(); it != bone.rotationDofs.rend(); ++it) {
        const auto [axis, index] = *it;
        const double c = cosines[size_t(index)], s = sines[size_t(index)];
        const int i = (axis + 1) % 3, j = (axis + 2) % 3;
        const glm::dvec3 xi = x[i], xj = x[j];
        x[i] = c * xi + s * xj;
        x[j] = c * xj - s * xi;
    }
}

JointTrajectories ForwardKinematics::computeAll(const Motion& motion, const ProgressCallback& progress) const
{
    if (motion.channelCount != m_channelCount)
        throw std::invalid_argument("ForwardKinematics: motion has " + std::to_string(motion.channelCount)
                                    + " channels per frame, skeleton expects " + std::to_string(m_channelCount));
    JointTrajectories result;
    result.frameCount = motion.frameCount();
    result.jointCount = boneCount();
    result.positions.resize(size_t(result.frameCount) * size_t(result.jointCount));
    for (int f = 0; f < result.frameCount; ++f) {
        if (f % 512 == 0 && !reportProgress(progress, double(f) / result.frameCount))
            throw OperationCancelled{};
        computeFrame(motion.frame(f), motion.anglesInDegrees,
                     std::span<glm::dvec3>(result.positions.data() + size_t(f) * size_t(result.jointCount),
                                           size_t(result.jointCount)));
    }
    reportProgress(progress, 1.0);
    return result;
}

} // namespace motioncuts
