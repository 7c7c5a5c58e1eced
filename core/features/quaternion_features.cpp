// SPDX-License-Identifier: MIT
#include "core/features/quaternion_features.h"

#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <stdexcept>
#include <string>

namespace motioncuts {

namespace {

glm::dvec3 unitAxis(Channel channel)
{
    switch (channel) {
    case Channel::RX: return {1.0, 0.0, 0.0};
    case Channel::RY: return {0.0, 1.0, 0.0};
    default: return {0.0, 0.0, 1.0};
    }
}

struct RotatedBone {
    int bone = 0;
    int firstChannel = 0;
};

} // namespace

FeatureMatrix quaternionFeatures(const Clip& clip, double workingFps)
{
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    if (!(workingFps > 0.0) || !std::isfinite(workingFps))
        throw std::invalid_argument("quaternionFeatures: workingFps must be positive and finite");
    if (!(motion.fps > 0.0) || !std::isfinite(motion.fps))
        throw std::invalid_argument("quaternionFeatures: the motion's fps must be positive and finite");
    if (motion.frameCount() > 0 && motion.channelCount != skeleton.channelCount())
        throw std::invalid_argument("quaternionFeatures: motion has " + std::to_string(motion.channelCount)
                                    + " channels per frame, the skeleton " + std::to_string(skeleton.channelCount()));

    const std::vector<int> offsets = skeleton.channelOffsets();
    std::vector<RotatedBone> rotated;
    FeatureMatrix result;
    result.fps = workingFps;
    for (size_t b = 0; b < skeleton.joints.size(); ++b) {
        bool hasRotation = false;
        for (Channel c : skeleton.joints[b].channels)
            hasRotation = hasRotation || isRotation(c);
        if (!hasRotation)
            continue; // e.g. CMU's hip joints: fixed bones carry no behaviour
        rotated.push_back({int(b), offsets[b]});
        for (const char* part : {".qw", ".qx", ".qy", ".qz"})
            result.names.push_back(skeleton.joints[b].name + part);
    }

    const int sourceFrames = motion.frameCount();
    const double ratio = motion.fps / workingFps;
    for (int i = 0;; ++i) {
        const long row = std::lround(double(i) * ratio);
        if (row >= sourceFrames)
            break;
        result.sourceRows.push_back(int(row));
    }

    const int frames = int(result.sourceRows.size());
    result.values.setZero(frames, 4 * Eigen::Index(rotated.size()));
    const double toRadians = motion.anglesInDegrees ? M_PI / 180.0 : 1.0;
    for (int i = 0; i < frames; ++i) {
        const std::span<const double> values = motion.frame(result.sourceRows[size_t(i)]);
        for (size_t j = 0; j < rotated.size(); ++j) {
            const Joint& bone = skeleton.joints[size_t(rotated[j].bone)];
            glm::dquat q(1.0, 0.0, 0.0, 0.0);
            const size_t count = bone.channels.size();
            for (size_t k = 0; k < count; ++k) {
                // In the order the rotations act (Joint::firstListedRotationFirst).
                const size_t d = bone.firstListedRotationFirst ? k : count - 1 - k;
                if (!isRotation(bone.channels[d]))
                    continue;
                const double angle = values[size_t(rotated[j].firstChannel) + d] * toRadians;
                // Later rotations act after earlier ones: left-multiply.
                q = glm::angleAxis(angle, unitAxis(bone.channels[d])) * q;
            }
            q = glm::normalize(q);
            Eigen::Vector4d v(q.w, q.x, q.y, q.z);
            const Eigen::Index col = 4 * Eigen::Index(j);
            if (i == 0) {
                if (v[0] < 0.0)
                    v = -v;
            } else if (v.dot(result.values.row(i - 1).segment<4>(col).transpose()) < 0.0) {
                v = -v;
            }
            result.values.row(i).segment<4>(col) = v.transpose();
        }
    }
    return result;
}

} // namespace motioncuts
