// SPDX-License-Identifier: MIT
#include "core/skeleton/acclaim_skeleton.h"

#include "core/skeleton/forward_kinematics.h"

#include <numbers>

namespace motioncuts {

Skeleton skeletonFromAcclaim(std::string name, const AcclaimSkeleton& acclaim, std::vector<AcclaimBoneDefinition> bones)
{
    Skeleton skeleton;
    skeleton.name = std::move(name);
    skeleton.metresPerUnit = 0.0254 / acclaim.lengthScale;
    const double angleUnit = acclaim.anglesInDegrees ? std::numbers::pi / 180.0 : 1.0;
    std::vector<char> hasChildren(bones.size(), 0);
    for (const AcclaimBoneDefinition& bone : bones)
        if (bone.parent >= 0 && size_t(bone.parent) < bones.size())
            hasChildren[size_t(bone.parent)] = 1;
    skeleton.joints.reserve(bones.size());
    for (size_t i = 0; i < bones.size(); ++i) {
        AcclaimBoneDefinition& bone = bones[i];
        Joint joint;
        joint.name = std::move(bone.name);
        joint.parent = bone.parent;
        joint.channels = std::move(bone.dofs);
        if (i == 0) {
            joint.offset = acclaim.rootPosition;
            joint.restAxes = ForwardKinematics::eulerToMatrix(acclaim.rootOrientation * angleUnit, acclaim.rootAxisOrder);
        } else {
            const AcclaimBone& parent = bones[size_t(bone.parent)].bone;
            joint.offset = parent.direction * parent.length;
            joint.restAxes = ForwardKinematics::eulerToMatrix(bone.bone.axis * angleUnit, bone.bone.axisOrder);
        }
        if (i > 0 && !hasChildren[i])
            joint.endSite = bone.bone.direction * bone.bone.length;
        for (Channel c : joint.channels)
            if (c == Channel::Length)
                joint.stretchAxis = bone.bone.direction;
        joint.acclaim = std::move(bone.bone);
        skeleton.joints.push_back(std::move(joint));
    }
    skeleton.acclaim = acclaim;
    return skeleton;
}

} // namespace motioncuts
