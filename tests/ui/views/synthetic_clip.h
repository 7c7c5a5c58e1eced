// SPDX-License-Identifier: MIT
#pragma once

// A hand-made stick figure for view tests: root + spine/head + two legs + two arms, one
// metre per file unit, root channels only. The root walks along +X by `stepMetres` a frame.

#include "core/skeleton/clip.h"

#include <glm/geometric.hpp>

#include <memory>

namespace motioncuts::test {

inline std::shared_ptr<Clip> syntheticClip(int frames = 60, int firstFrame = 1, double stepMetres = 0.01)
{
    auto clip = std::make_shared<Clip>();
    Skeleton& s = clip->skeleton;
    s.lengthScale = 0.0254; // metresPerUnit() == 1
    s.rootPosition = {0.0, 1.0, 0.0};
    Bone root;
    root.name = "root";
    root.parent = -1;
    root.dofs = {Channel::TX, Channel::TY, Channel::TZ, Channel::RX, Channel::RY, Channel::RZ};
    s.bones.push_back(root);
    auto add = [&](const char* name, int parent, glm::dvec3 direction, double length) {
        Bone b;
        b.name = name;
        b.id = int(s.bones.size());
        b.parent = parent;
        b.direction = direction;
        b.length = length;
        s.bones.push_back(b);
        return int(s.bones.size()) - 1;
    };
    const int spine = add("spine", 0, {0, 1, 0}, 0.5);
    add("head", spine, {0, 1, 0}, 0.25);
    const int lfemur = add("lfemur", 0, {0.1, -1, 0}, 0.5);
    add("ltibia", lfemur, {0, -1, 0}, 0.45);
    const int rfemur = add("rfemur", 0, {-0.1, -1, 0}, 0.5);
    add("rtibia", rfemur, {0, -1, 0}, 0.45);
    add("lhumerus", spine, {1, -0.2, 0}, 0.55);
    add("rhumerus", spine, {-1, -0.2, 0}, 0.55);
    for (Bone& b : s.bones) b.direction = glm::length(b.direction) > 0 ? glm::normalize(b.direction) : b.direction;

    Motion& m = clip->motion;
    m.firstFrame = firstFrame;
    m.fps = 120.0;
    m.channelCount = s.channelCount();
    m.values.assign(std::size_t(frames) * std::size_t(m.channelCount), 0.0);
    for (int f = 0; f < frames; ++f) m.values[std::size_t(f) * std::size_t(m.channelCount)] = f * stepMetres;
    return clip;
}

} // namespace motioncuts::test
