// SPDX-License-Identifier: MIT
// motioncuts-cli info CLIP.amc [--asf FILE] [--fps F] [--json]: what is in a clip.
#include "info_command.h"

#include "json_report.h"

#include "core/skeleton/clip.h"

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>

#include <cstdio>
#include <memory>
#include <ostream>

namespace motioncuts::cli {

namespace {

using Json = nlohmann::ordered_json;

void writeJson(const Clip& clip, std::ostream& out)
{
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    Json bones = Json::array();
    for (const Bone& bone : skeleton.bones) {
        Json dofs = Json::array();
        for (Channel dof : bone.dofs)
            dofs.push_back(std::string(channelName(dof)));
        bones.push_back({{"name", bone.name},
                         {"parent", bone.parent < 0 ? Json() : Json(skeleton.bones[size_t(bone.parent)].name)},
                         {"dofs", dofs}});
    }
    writeJsonReport(out, {{"clip", clip.amcPath},
                          {"asf", clip.asfPath},
                          {"skeleton", skeleton.name},
                          {"dofs", skeleton.channelCount()},
                          {"frames", motion.frameCount()},
                          {"first_frame", motion.firstFrame},
                          {"last_frame", motion.firstFrame + motion.frameCount() - 1},
                          {"fps", motion.fps},
                          {"duration_seconds", motion.durationSeconds()},
                          {"angles", motion.anglesInDegrees ? "degrees" : "radians"},
                          {"bones", bones}});
}

} // namespace

int runInfo(const InfoOptions& options, std::ostream& out)
{
    const Clip clip = options.clip.load(options.clipPath);
    if (options.json) {
        writeJson(clip, out);
        return ExitOk;
    }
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

CommandAction addInfoCommand(CLI::App& app)
{
    auto options = std::make_shared<InfoOptions>();
    CLI::App* command = app.add_subcommand("info", "Describe a clip: skeleton, bones and their degrees of freedom, frames, rate");
    command->add_option("clip", options->clipPath, "The clip (.amc)")->required();
    options->clip.addTo(*command);
    command->add_flag("--json", options->json, "Write the report as a JSON object");
    return [options](std::ostream& out, std::ostream&) { return runInfo(*options, out); };
}

} // namespace motioncuts::cli
