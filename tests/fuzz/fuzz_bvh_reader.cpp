// SPDX-License-Identifier: MIT
// libFuzzer target: any bytes either parse into a consistent BVH Clip (a hierarchy forward
// kinematics accepts, finite values within 1e6, a positive frame rate, a guessed unit and root)
// or raise ParseError. Any other exception, a crash, a sanitizer report or a hang is a bug.

#include "core/io/bvh_reader.h"
#include "core/io/parse_error.h"
#include "core/skeleton/forward_kinematics.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const motioncuts::Clip clip = motioncuts::BvhReader::parse(text, "fuzz.bvh");
        const motioncuts::Skeleton& skeleton = clip.skeleton;
        const motioncuts::Motion& motion = clip.motion;
        // Invariants every consumer relies on.
        if (skeleton.joints.empty() || skeleton.joints[0].parent != -1 || clip.format != motioncuts::ClipFormat::Bvh)
            std::abort();
        for (std::size_t i = 1; i < skeleton.joints.size(); ++i) {
            const motioncuts::Joint& joint = skeleton.joints[i];
            if (joint.parent < 0 || joint.parent >= int(i) || joint.name.empty())
                std::abort();
            if (skeleton.findJoint(joint.name) != int(i))
                std::abort(); // names must be unique, case-insensitively
        }
        if (motion.channelCount != skeleton.channelCount() || motion.firstFrame != 1
            || motion.values.size() != std::size_t(motion.frameCount()) * std::size_t(motion.channelCount))
            std::abort();
        if (!(motion.fps > 0.0) || !std::isfinite(motion.fps))
            std::abort();
        for (double v : motion.values)
            if (!std::isfinite(v) || std::abs(v) > 1e6)
                std::abort();
        if (!(skeleton.metresPerUnit > 0.0) || skeleton.rootJoint < 0
            || skeleton.rootJoint >= int(skeleton.joints.size()))
            std::abort();
        // The clip must be drawable: forward kinematics of its first frames gives finite points.
        const motioncuts::ForwardKinematics fk(skeleton);
        motioncuts::Motion head = motion;
        head.values.resize(std::min<std::size_t>(head.values.size(), 2 * std::size_t(head.channelCount)));
        const motioncuts::JointTrajectories points = fk.computeDrawing(head);
        for (const auto& p : points.positions)
            if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
                std::abort();
    } catch (const motioncuts::ParseError&) {
        // Expected for bad input.
    }
    return 0;
}
