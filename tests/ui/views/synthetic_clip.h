// SPDX-License-Identifier: MIT
#pragma once

// A hand-made stick figure for view tests: root + spine/head + two legs + two arms, one
// metre per file unit, root channels only. The root walks along +X by `stepMetres` a frame.

#include "core/skeleton/acclaim_skeleton.h"
#include "core/skeleton/clip.h"

#include <glm/geometric.hpp>

#include <memory>

namespace motioncuts::test {

inline std::shared_ptr<Clip> syntheticClip(int frames = 60, int firstFrame = 1, double stepMetres = 0.01)
{
    auto clip = std::make_shared<Clip>();
    AcclaimSkeleton acclaim;
    acclaim.lengthScale = 0.0254; // metresPerUnit == 1
    acclaim.rootPosition = {0.0, 1.0, 0.0};
    std::vector<AcclaimBoneDefinition> bones(1);
    bones[0].name = "root";
    bones[0].dofs = {Channel::TX, Channel::TY, Channel::TZ, Channel::RX, Channel::RY, Channel::RZ};
    auto add = [&](const char* name, int parent, glm::dvec3 direction, double length) {
        AcclaimBoneDefinition b;
        b.name = name;
        b.bone.id = int(bones.size());
        b.parent = parent;
        b.bone.direction = glm::normalize(direction);
        b.bone.length = length;
        bones.push_back(b);
        return int(bones.size()) - 1;
    };
    const int spine = add("spine", 0, {0, 1, 0}, 0.5);
    add("head", spine, {0, 1, 0}, 0.25);
    const int lfemur = add("lfemur", 0, {0.1, -1, 0}, 0.5);
    add("ltibia", lfemur, {0, -1, 0}, 0.45);
    const int rfemur = add("rfemur", 0, {-0.1, -1, 0}, 0.5);
    add("rtibia", rfemur, {0, -1, 0}, 0.45);
    add("lhumerus", spine, {1, -0.2, 0}, 0.55);
    add("rhumerus", spine, {-1, -0.2, 0}, 0.55);
    clip->skeleton = skeletonFromAcclaim("synthetic", acclaim, std::move(bones));
    const Skeleton& s = clip->skeleton;

    Motion& m = clip->motion;
    m.firstFrame = firstFrame;
    m.fps = 120.0;
    m.channelCount = s.channelCount();
    m.values.assign(std::size_t(frames) * std::size_t(m.channelCount), 0.0);
    for (int f = 0; f < frames; ++f) m.values[std::size_t(f) * std::size_t(m.channelCount)] = f * stepMetres;
    return clip;
}

} // namespace motioncuts::test
