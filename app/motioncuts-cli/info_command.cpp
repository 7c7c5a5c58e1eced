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
    const Arguments arguments(args, {"asf", "fps"}, {});
    if (arguments.positionals().size() != 1)
        throw UsageError{"info needs exactly one CLIP.amc"};
    const Clip clip = loadClipFrom(arguments, arguments.positionals()[0]);
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;

    char duration[32];
    std::snprintf(duration, sizeof duration, "%.3f", motion.durationSeconds());
    out << "clip: " << clip.amcPath << '\n'
        << "asf: " << clip.asfPath << '\n'
        << "skeleton: " << skeleton.name << '\n'
        << "bones: " << skeleton.bones.size() << " (root included)\n"
        << "dofs: " << skeleton.channelCount() << '\n'
        << "frames: " << motion.frameCount() << '\n'
        << "first frame: " << motion.firstFrame << '\n'
        << "last frame: " << (motion.firstFrame + motion.frameCount() - 1) << '\n'
        << "fps: " << motion.fps << '\n'
        << "duration: " << duration << " s\n"
        << "angles: " << (motion.anglesInDegrees ? "degrees" : "radians") << '\n'
        << "bone list (name, parent, dofs):\n";
    for (const Bone& bone : skeleton.bones) {
        out << "  " << bone.name << "  " << (bone.parent < 0 ? "-" : skeleton.bones[size_t(bone.parent)].name) << " ";
        if (bone.dofs.empty())
            out << " (none)";
        for (Channel dof : bone.dofs)
            out << ' ' << channelName(dof);
        out << '\n';
    }
    return ExitOk;
}

} // namespace motioncuts::cli
