// SPDX-License-Identifier: MIT
// libFuzzer target: any bytes either parse into a well-formed Skeleton or raise ParseError.
// Any other exception, a crash, a sanitizer report or a hang is a bug.

#include "core/io/asf_reader.h"
#include "core/io/parse_error.h"

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size)
{
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        const motioncuts::Skeleton skeleton = motioncuts::AsfReader::parse(text, "fuzz.asf");
        // Invariants every consumer relies on.
        if (skeleton.joints.empty() || skeleton.joints[0].name != "root" || skeleton.joints[0].parent != -1)
            std::abort();
        for (std::size_t i = 1; i < skeleton.joints.size(); ++i) {
            const motioncuts::Joint& joint = skeleton.joints[i];
            if (!joint.acclaim)
                std::abort();
            const motioncuts::AcclaimBone& bone = *joint.acclaim;
            if (joint.parent < 0 || joint.parent >= int(i) || !(bone.length >= 0.0))
                std::abort();
            if (!(std::abs(bone.direction.x) + std::abs(bone.direction.y) + std::abs(bone.direction.z) > 0.0))
                std::abort();
            if (!bone.limits.empty() && bone.limits.size() != joint.channels.size())
                std::abort();
            if (skeleton.findJoint(joint.name) != int(i))
                std::abort(); // names must be unique, case-insensitively
        }
    } catch (const motioncuts::ParseError&) {
        // Expected for bad input.
    }
    return 0;
}
