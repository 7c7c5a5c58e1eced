// SPDX-License-Identifier: MIT
#include "core/skeleton/recentred_motion.h"

#include <stdexcept>
#include <string>

namespace motioncuts {

Motion recentredMotion(const Skeleton& skeleton, const Motion& motion)
{
    if (skeleton.channelCount() != motion.channelCount)
        throw std::invalid_argument("the motion has " + std::to_string(motion.channelCount) + " channels, the skeleton "
                                    + std::to_string(skeleton.channelCount()));
    if (motion.frameCount() == 0)
        throw std::invalid_argument("cannot recentre a motion without frames");
    const int root = skeleton.rootJoint;
    const Joint& joint = skeleton.joints[size_t(root)];
    const int offset = skeleton.channelOffsets()[size_t(root)];
    int translation[3] = {-1, -1, -1}; // channel index per axis
    for (size_t c = 0; c < joint.channels.size(); ++c) {
        const Channel ch = joint.channels[c];
        if (isTranslation(ch))
            translation[ch == Channel::TX ? 0 : ch == Channel::TY ? 1 : 2] = offset + int(c);
    }
    // The root's place in the first frame, in file axes: the fixed joints above it, then its
    // own offset with its translation channels added to it or in its place.
    glm::dvec3 place(0.0);
    for (int j = skeleton.joints[size_t(root)].parent; j >= 0; j = skeleton.joints[size_t(j)].parent)
        place += skeleton.joints[size_t(j)].offset;
    const auto first = motion.frame(0);
    for (int axis = 0; axis < 3; ++axis) {
        const double t = translation[axis] >= 0 ? first[size_t(translation[axis])] : 0.0;
        place[axis] += (joint.translationReplacesOffset && translation[axis] >= 0) ? t : joint.offset[axis] + t;
    }
    const int up = skeleton.up == UpAxis::Y ? 1 : 2;
    Motion out = motion;
    for (int axis = 0; axis < 3; ++axis) {
        if (axis == up || translation[axis] < 0)
            continue;
        for (int row = 0; row < out.frameCount(); ++row)
            out.values[size_t(row) * size_t(out.channelCount) + size_t(translation[axis])] -= place[axis];
    }
    return out;
}

} // namespace motioncuts
