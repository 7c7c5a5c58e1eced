// SPDX-License-Identifier: MIT
#include "core/features/quaternion_features.h"

#include "core/skeleton/forward_kinematics.h"

#include <glm/gtc/quaternion.hpp>
#include <glm/matrix.hpp>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace motioncuts {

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

    std::vector<int> rotated; // joints with rotation channels
    FeatureMatrix result;
    result.fps = workingFps;
    for (size_t j = 0; j < skeleton.joints.size(); ++j) {
        const std::vector<Channel>& channels = skeleton.joints[j].channels;
        if (std::none_of(channels.begin(), channels.end(), isRotation))
            continue; // e.g. CMU's hip joints: fixed bones carry no behaviour
        rotated.push_back(int(j));
        for (const char* part : {".qw", ".qx", ".qy", ".qz"})
            result.names.push_back(skeleton.joints[j].name + part);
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
    if (frames == 0)
        return result;
    const ForwardKinematics fk(skeleton);
    std::vector<glm::dvec3> tips(skeleton.joints.size());
    std::vector<glm::dmat3> world(skeleton.joints.size());
    for (int i = 0; i < frames; ++i) {
        fk.computeFrame(motion.frame(result.sourceRows[size_t(i)]), motion.anglesInDegrees, tips, world);
        for (size_t j = 0; j < rotated.size(); ++j) {
            const size_t joint = size_t(rotated[j]);
            const int parent = skeleton.joints[joint].parent;
            const glm::dmat3 local = parent < 0 ? world[joint] : glm::transpose(world[size_t(parent)]) * world[joint];
            const glm::dquat q = glm::normalize(glm::quat_cast(local));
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
