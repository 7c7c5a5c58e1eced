// SPDX-License-Identifier: MIT
// motioncuts-cli info CLIP.amc [--asf FILE] [--fps F]: what is in a clip.
#include "arguments.h"
#include "clip_options.h"
#include "command.h"

#include "core/skeleton/clip.h"

#include <cstdio>
#include <ostream>

namespace motioncuts::cli {

int runInfo(const std::vector<std::string>& args, std::ostream& out)
{
    const Arguments arguments(args, {"asf", "fps", "units", "up"}, {});
    if (arguments.positionals().size() != 1)
        throw UsageError{"info needs exactly one CLIP.amc"};
    const Clip clip = loadClipFrom(arguments, arguments.positionals()[0]);
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;

    char duration[32];
    std::snprintf(duration, sizeof duration, "%.3f", motion.durationSeconds());
    out << "clip: " << clip.motionPath << '\n'
        << "format: " << (clip.format == ClipFormat::Bvh ? "bvh" : "asf/amc") << '\n'
        << "asf: " << clip.skeletonPath << '\n'
        << "skeleton: " << skeleton.name << '\n'
        << "joints: " << skeleton.joints.size() << " (root included)\n"
        << "root joint: " << skeleton.joints[size_t(skeleton.rootJoint)].name << '\n'
        << "metres per unit: " << skeleton.metresPerUnit << '\n'
        << "up axis: " << (skeleton.up == UpAxis::Y ? "y" : "z") << '\n'
        << "dofs: " << skeleton.channelCount() << '\n'
        << "frames: " << motion.frameCount() << '\n'
        << "first frame: " << motion.firstFrame << '\n'
        << "last frame: " << (motion.firstFrame + motion.frameCount() - 1) << '\n'
        << "fps: " << motion.fps << '\n'
        << "duration: " << duration << " s\n"
        << "angles: " << (motion.anglesInDegrees ? "degrees" : "radians") << '\n'
        << "joint list (name, parent, channels):\n";
    for (const Joint& bone : skeleton.joints) {
        out << "  " << bone.name << "  " << (bone.parent < 0 ? "-" : skeleton.joints[size_t(bone.parent)].name) << " ";
        if (bone.channels.empty())
            out << " (none)";
        for (Channel dof : bone.channels)
            out << ' ' << channelName(dof);
        out << '\n';
    }
    return ExitOk;
}

} // namespace motioncuts::cli
