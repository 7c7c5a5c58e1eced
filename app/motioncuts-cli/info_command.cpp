// SPDX-License-Identifier: MIT
// motioncuts-cli info CLIP [--asf FILE] [--fps F] [--units U] [--up A] [--json]: what is in a clip.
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

const char* formatName(ClipFormat format) { return format == ClipFormat::Bvh ? "bvh" : "asf/amc"; }

void writeJson(const Clip& clip, std::ostream& out)
{
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    Json joints = Json::array();
    for (const Joint& joint : skeleton.joints) {
        Json channels = Json::array();
        for (Channel channel : joint.channels)
            channels.push_back(std::string(channelName(channel)));
        joints.push_back({{"name", joint.name},
                          {"parent", joint.parent < 0 ? Json() : Json(skeleton.joints[size_t(joint.parent)].name)},
                          {"channels", channels}});
    }
    writeJsonReport(out, {{"clip", clip.motionPath},
                          {"format", formatName(clip.format)},
                          {"asf", clip.skeletonPath},
                          {"skeleton", skeleton.name},
                          {"root_joint", skeleton.joints[size_t(skeleton.rootJoint)].name},
                          {"metres_per_unit", skeleton.metresPerUnit},
                          {"up_axis", skeleton.up == UpAxis::Y ? "y" : "z"},
                          {"dofs", skeleton.channelCount()},
                          {"frames", motion.frameCount()},
                          {"first_frame", motion.firstFrame},
                          {"last_frame", motion.firstFrame + motion.frameCount() - 1},
                          {"fps", motion.fps},
                          {"duration_seconds", motion.durationSeconds()},
                          {"angles", motion.anglesInDegrees ? "degrees" : "radians"},
                          {"joints", joints}});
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
    out << "clip: " << clip.motionPath << '\n'
        << "format: " << formatName(clip.format) << '\n'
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
    for (const Joint& joint : skeleton.joints) {
        out << "  " << joint.name << "  " << (joint.parent < 0 ? "-" : skeleton.joints[size_t(joint.parent)].name) << " ";
        if (joint.channels.empty())
            out << " (none)";
        for (Channel channel : joint.channels)
            out << ' ' << channelName(channel);
        out << '\n';
    }
    return ExitOk;
}

CommandAction addInfoCommand(CLI::App& app)
{
    auto options = std::make_shared<InfoOptions>();
    CLI::App* command = app.add_subcommand("info", "Describe a clip (AMC or BVH): skeleton, joints and their channels, unit, up axis, frames, rate");
    command->add_option("clip", options->clipPath, "The clip (.amc or .bvh; - reads it from standard input)")->required();
    options->clip.addTo(*command);
    command->add_flag("--json", options->json, "Write the report as a JSON object");
    return [options](std::ostream& out, std::ostream&) { return runInfo(*options, out); };
}

} // namespace motioncuts::cli
