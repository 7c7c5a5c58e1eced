// SPDX-License-Identifier: MIT
#pragma once

#include <glm/vec3.hpp>

#include <cstddef>
#include <vector>

namespace motioncuts {

/// World positions of every bone's end point for every frame of a motion, as computed by
/// ForwardKinematics. Metres, Y up (Acclaim/CMU convention); frame-major: the positions of
/// frame f are positions[f * jointCount .. (f + 1) * jointCount). Joint j is bone j of the
/// skeleton (joint 0: the root position).
struct JointTrajectories {
    int frameCount = 0;
    int jointCount = 0;
    std::vector<glm::dvec3> positions;

    const glm::dvec3& at(int frame, int joint) const
    {
        return positions[size_t(frame) * size_t(jointCount) + size_t(joint)];
    }
    glm::dvec3& at(int frame, int joint) { return positions[size_t(frame) * size_t(jointCount) + size_t(joint)]; }
};

} // namespace motioncuts
