// SPDX-License-Identifier: MIT
#include "core/skeleton/forward_kinematics.h"

#include <glm/matrix.hpp>

#include <algorithm>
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

glm::dmat3 ForwardKinematics::upToY(UpAxis up)
{
    if (up == UpAxis::Y)
        return glm::dmat3(1.0);
    // -90 degrees about X: (x, y, z) -> (x, z, -y), so +Z becomes +Y.
    glm::dmat3 r(0.0);
    r[0][0] = 1.0;
    r[1][2] = -1.0; // column y -> -z
    r[2][1] = 1.0;  // column z -> +y
    return r;
}

ForwardKinematics::ForwardKinematics(const Skeleton& skeleton)
    : m_metresPerUnit(skeleton.metresPerUnit)
    , m_rootJoint(skeleton.rootJoint)
{
    if (skeleton.joints.empty())
        throw std::invalid_argument("ForwardKinematics: skeleton has no joints");
    if (skeleton.joints[0].parent != -1)
        throw std::invalid_argument("ForwardKinematics: joints[0] must be the top of the hierarchy");
    if (!(m_metresPerUnit > 0) || !std::isfinite(m_metresPerUnit))
        throw std::invalid_argument("ForwardKinematics: the length unit must be positive");
    if (m_rootJoint < 0 || size_t(m_rootJoint) >= skeleton.joints.size())
        throw std::invalid_argument("ForwardKinematics: the root joint is not a joint of the skeleton");

    m_up = upToY(skeleton.up);
    m_turnUp = skeleton.up != UpAxis::Y;
    const size_t n = skeleton.joints.size();
    m_joints.resize(n);
    m_c.resize(n);
    std::vector<int> firstChild(n, -1);
    for (size_t i = 1; i < n; ++i) {
        const int parent = skeleton.joints[i].parent;
        if (parent < 0 || size_t(parent) >= i)
            throw std::invalid_argument("ForwardKinematics: joint '" + skeleton.joints[i].name
                                        + "' does not come after its parent");
        if (firstChild[size_t(parent)] < 0)
            firstChild[size_t(parent)] = int(i);
    }

    int channel = 0;
    std::vector<int> lengthChannelOf(n, -1);
    for (size_t i = 0; i < n; ++i) {
        const Joint& joint = skeleton.joints[i];
        JointData& data = m_joints[i];
        data.parent = joint.parent;
        m_c[i] = joint.restAxes;
        data.cInverse = glm::transpose(joint.restAxes); // a rotation's inverse is its transpose
        const glm::dmat3 parentInverse = i == 0 ? glm::dmat3(1.0) : m_joints[size_t(joint.parent)].cInverse;
        data.fromParentAxes = i == 0 ? (m_turnUp ? m_up * joint.restAxes : joint.restAxes) : parentInverse * joint.restAxes;
        data.localOffset = i == 0 ? (m_turnUp ? m_up * joint.offset : joint.offset) * m_metresPerUnit
                                  : parentInverse * joint.offset * m_metresPerUnit;
        // The segment end: the End Site, else the first child's offset (an Acclaim bone's end).
        const glm::dvec3 end = joint.endSite ? *joint.endSite
                               : firstChild[i] >= 0 ? skeleton.joints[size_t(firstChild[i])].offset
                                                    : glm::dvec3(0.0);
        data.localTip = data.cInverse * end * m_metresPerUnit;
        data.localStretch = data.cInverse * joint.stretchAxis;
        data.offset = joint.offset * m_metresPerUnit;
        data.translationReplacesOffset = joint.translationReplacesOffset;
        if (i > 0) {
            data.parentStretch = parentInverse * skeleton.joints[size_t(joint.parent)].stretchAxis;
            data.parentLengthChannel = lengthChannelOf[size_t(joint.parent)];
        }
        if (joint.endSite) {
            m_endSiteJoints.push_back(int(i));
            m_endSites.push_back(data.cInverse * *joint.endSite * m_metresPerUnit);
        }
        const size_t firstRotation = data.rotationDofs.size();
        for (Channel dof : joint.channels) {
            switch (dof) {
            case Channel::RX: data.rotationDofs.emplace_back(0, channel); m_rotationChannels.push_back(channel); break;
            case Channel::RY: data.rotationDofs.emplace_back(1, channel); m_rotationChannels.push_back(channel); break;
            case Channel::RZ: data.rotationDofs.emplace_back(2, channel); m_rotationChannels.push_back(channel); break;
            case Channel::TX: data.translationChannels[0] = channel; data.translates = true; break;
            case Channel::TY: data.translationChannels[1] = channel; data.translates = true; break;
            case Channel::TZ: data.translationChannels[2] = channel; data.translates = true; break;
            case Channel::Length: data.lengthChannel = channel; break;
            }
            ++channel;
        }
        if (!joint.firstListedRotationFirst)
            std::reverse(data.rotationDofs.begin() + std::ptrdiff_t(firstRotation), data.rotationDofs.end());
        lengthChannelOf[i] = data.lengthChannel;
    }
    m_channelCount = channel;
    for (int j = m_rootJoint; j >= 0; j = m_joints[size_t(j)].parent)
        m_rootChain.insert(m_rootChain.begin(), j);
}

glm::dmat3 ForwardKinematics::localRotation(const JointData& joint, std::span<const double> channels,
                                            double toRadians) const
{
    const size_t index = size_t(&joint - m_joints.data());
    glm::dmat3 l(1.0);
    if (!joint.rotationDofs.empty()) {
        glm::dmat3 m(1.0);
        for (const auto& [axis, channel] : joint.rotationDofs)
            m = axisRotation(axis, channels[size_t(channel)] * toRadians) * m;
        l = m_c[index] * m * joint.cInverse;
    }
    return index == 0 && m_turnUp ? m_up * l : l;
}

void ForwardKinematics::computeLocalRotations(std::span<const double> channels, bool anglesInDegrees,
                                              std::span<glm::dmat3> localRotations) const
{
    checkChannels(channels);
    if (localRotations.size() != m_joints.size())
        throw std::invalid_argument("ForwardKinematics: output span must hold one entry per joint");
    const double toRadians = anglesInDegrees ? kDegrees : 1.0;
    for (size_t i = 0; i < m_joints.size(); ++i)
        localRotations[i] = localRotation(m_joints[i], channels, toRadians);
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
                                     std::span<glm::dvec3> tips, std::span<glm::dmat3> rotations,
                                     std::span<glm::dvec3> origins) const
{
    // Only the rotation channels' entries are written and read.
    thread_local std::vector<double> sines, cosines;
    sines.resize(channels.size());
    cosines.resize(channels.size());
    sinCos(channels, anglesInDegrees, sines, cosines);
    computeFrame(channels, sines, cosines, tips, rotations, origins);
}

void ForwardKinematics::computeFrame(std::span<const double> channels, std::span<const double> sines,
                                     std::span<const double> cosines, std::span<glm::dvec3> tips,
                                     std::span<glm::dmat3> rotations, std::span<glm::dvec3> origins) const
{
    checkChannels(channels);
    if (sines.size() != channels.size() || cosines.size() != channels.size())
        throw std::invalid_argument("ForwardKinematics: sine and cosine spans must hold one entry per channel");
    const size_t n = m_joints.size();
    if (tips.size() != n || (!rotations.empty() && rotations.size() != n) || (!origins.empty() && origins.size() != n))
        throw std::invalid_argument("ForwardKinematics: output spans must hold one entry per joint");

    // In the joints' own axes: with H_j = G_j C_j, G_j = G_p C_j M_j C_j^-1 becomes
    // H_j = H_p (C_p^-1 C_j) M_j, one constant product and M_j's elementary rotations applied
    // to two columns each; offsets and segment ends are stored in the parent's / own axes.
    // About half the flops of forming every L_j (86_01, all 4,579 frames: 4.1 instead of 6.8 ms).
    thread_local std::vector<glm::dmat3> axesScratch;
    thread_local std::vector<glm::dvec3> originScratch;
    axesScratch.resize(n);
    std::span<glm::dmat3> inJointAxes = axesScratch;
    std::span<glm::dvec3> origin = origins;
    if (origin.empty()) {
        originScratch.resize(n);
        origin = originScratch;
    }
    auto translation = [&](const JointData& joint) {
        glm::dvec3 t(0.0);
        for (int axis = 0; axis < 3; ++axis)
            if (joint.translationChannels[axis] >= 0)
                t[axis] = channels[size_t(joint.translationChannels[axis])];
        return t * m_metresPerUnit;
    };
    auto tipOf = [&](size_t i) {
        const JointData& joint = m_joints[i];
        glm::dvec3 local = joint.localTip;
        if (joint.lengthChannel >= 0)
            local += joint.localStretch * (channels[size_t(joint.lengthChannel)] * m_metresPerUnit);
        return origin[i] + inJointAxes[i] * local;
    };

    // The joint's place relative to its parent, in the parent's rest frame, before C_p^-1.
    auto placed = [&](const JointData& joint) {
        glm::dvec3 t = translation(joint);
        if (joint.translationReplacesOffset)
            for (int axis = 0; axis < 3; ++axis)
                if (joint.translationChannels[axis] < 0)
                    t[axis] = joint.offset[axis];
        return t;
    };

    const JointData& top = m_joints[0];
    if (!top.translates)
        origin[0] = top.localOffset;
    else if (top.translationReplacesOffset)
        origin[0] = m_turnUp ? m_up * placed(top) : placed(top);
    else
        origin[0] = top.localOffset + (m_turnUp ? m_up * translation(top) : translation(top));
    inJointAxes[0] = top.fromParentAxes;
    applyMotion(top, sines, cosines, inJointAxes[0]);
    tips[0] = tipOf(0);

    // Parents precede children (checked in the constructor), so one forward pass suffices.
    for (size_t i = 1; i < n; ++i) {
        const JointData& joint = m_joints[i];
        const size_t p = size_t(joint.parent);
        glm::dvec3 local = joint.localOffset;
        if (joint.translates)
            local = joint.translationReplacesOffset ? m_joints[p].cInverse * placed(joint)
                                                    : local + m_joints[p].cInverse * translation(joint);
        if (joint.parentLengthChannel >= 0)
            local += joint.parentStretch * (channels[size_t(joint.parentLengthChannel)] * m_metresPerUnit);
        origin[i] = origin[p] + inJointAxes[p] * local;
        inJointAxes[i] = inJointAxes[p] * joint.fromParentAxes;
        applyMotion(joint, sines, cosines, inJointAxes[i]);
        tips[i] = tipOf(i);
    }
    for (size_t i = 0; i < rotations.size(); ++i)
        rotations[i] = inJointAxes[i] * m_joints[i].cInverse;
}

glm::dmat3 ForwardKinematics::rootRotation(std::span<const double> sines, std::span<const double> cosines) const
{
    if (sines.size() != size_t(m_channelCount) || cosines.size() != size_t(m_channelCount))
        throw std::invalid_argument("ForwardKinematics: sine and cosine spans must hold one entry per channel");
    glm::dmat3 x(1.0);
    for (size_t k = 0; k < m_rootChain.size(); ++k) {
        const JointData& joint = m_joints[size_t(m_rootChain[k])];
        x = k == 0 ? joint.fromParentAxes : x * joint.fromParentAxes;
        applyMotion(joint, sines, cosines, x);
    }
    return x * m_joints[size_t(m_rootJoint)].cInverse;
}

void ForwardKinematics::checkChannels(std::span<const double> channels) const
{
    if (channels.size() != size_t(m_channelCount))
        throw std::invalid_argument("ForwardKinematics: frame has " + std::to_string(channels.size())
                                    + " channels, skeleton expects " + std::to_string(m_channelCount));
}

void ForwardKinematics::applyMotion(const JointData& joint, std::span<const double> sines,
                                    std::span<const double> cosines, glm::dmat3& x)
{
    // X * M with M = R_last ... R_first: right-multiply by the last dof's rotation first. A
    // rotation about axis a mixes only the other two columns i, j (cyclic order after a).
    for (auto it = joint.rotationDofs.rbegin(); it != joint.rotationDofs.rend(); ++it) {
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
    result.jointCount = jointCount();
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

JointTrajectories ForwardKinematics::computeDrawing(const Motion& motion) const
{
    if (motion.channelCount != m_channelCount)
        throw std::invalid_argument("ForwardKinematics: motion has " + std::to_string(motion.channelCount)
                                    + " channels per frame, skeleton expects " + std::to_string(m_channelCount));
    JointTrajectories result;
    result.frameCount = motion.frameCount();
    result.jointCount = drawingPointCount();
    result.positions.resize(size_t(result.frameCount) * size_t(result.jointCount));
    for (int f = 0; f < result.frameCount; ++f)
        computeDrawingFrame(motion.frame(f), motion.anglesInDegrees,
                            std::span<glm::dvec3>(result.positions.data() + size_t(f) * size_t(result.jointCount),
                                                  size_t(result.jointCount)));
    return result;
}

void ForwardKinematics::computeDrawingFrame(std::span<const double> channels, bool anglesInDegrees,
                                            std::span<glm::dvec3> points) const
{
    const size_t n = m_joints.size();
    if (points.size() != n + m_endSites.size())
        throw std::invalid_argument("ForwardKinematics: " + std::to_string(points.size()) + " drawing points given, "
                                    + std::to_string(n + m_endSites.size()) + " needed");
    std::vector<glm::dvec3> tips(n);
    std::vector<glm::dmat3> rotations(n);
    computeFrame(channels, anglesInDegrees, tips, rotations, points.first(n));
    for (size_t e = 0; e < m_endSites.size(); ++e) {
        const size_t j = size_t(m_endSiteJoints[e]);
        points[n + e] = points[j] + rotations[j] * (m_c[j] * m_endSites[e]);
    }
}

std::vector<int> ForwardKinematics::drawingParents() const
{
    std::vector<int> parents;
    parents.reserve(m_joints.size() + m_endSiteJoints.size());
    for (const JointData& joint : m_joints)
        parents.push_back(joint.parent);
    parents.insert(parents.end(), m_endSiteJoints.begin(), m_endSiteJoints.end());
    return parents;
}

} // namespace motioncuts
