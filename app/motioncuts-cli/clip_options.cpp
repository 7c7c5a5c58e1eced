// SPDX-License-Identifier: MIT
#include "clip_options.h"

#include "command.h"

#include "core/io/clip_loader.h"
#include "core/skeleton/clip_conventions.h"

#include <CLI/CLI.hpp>

#include <iostream>
#include <iterator>
#include <stdexcept>

namespace motioncuts::cli {

void ClipOptions::addTo(CLI::App& command, bool singleClip)
{
    if (singleClip)
        command.add_option("--input-format", inputFormat,
                           "Format of the clip when its name does not tell; required when the clip is - (standard input)")
            ->check(CLI::IsMember({"amc", "bvh"}));
    command.add_option("--asf", asfPath, "Skeleton file of an AMC clip (default: the .asf beside the .amc)");
    command.add_option("--fps", fps, "Capture rate of the AMC file in frames per second")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    command.add_option("--units", units, "Length unit of the clip, overriding the file's (BVH: the guess from the body's height)")
        ->check(CLI::IsMember({"m", "cm", "in", "mm"}));
    command.add_option("--up", up, "Up axis of the clip (default: Y for AMC, read off the motion for BVH)")
        ->check(CLI::IsMember({"y", "z", "Y", "Z"}));
}

Clip ClipOptions::load(const std::string& path) const
{
    // Also checked here for callers that fill the struct without parsing.
    if (!(fps > 0.0))
        throw UsageError{"--fps must be positive"};
    ClipLoadOptions options;
    options.skeletonPath = asfPath;
    options.amcFps = fps;
    if (!units.empty()) {
        options.metresPerUnit = metresPerUnitFromName(units);
        if (!options.metresPerUnit)
            throw UsageError{"--units must be m, cm, in or mm"};
    }
    if (!up.empty()) {
        options.up = upAxisFromName(up);
        if (!options.up)
            throw UsageError{"--up must be y or z"};
    }
    if (!inputFormat.empty() && inputFormat != "amc" && inputFormat != "bvh")
        throw UsageError{"--input-format must be amc or bvh"};
    if (!inputFormat.empty())
        options.format = inputFormat == "bvh" ? ClipFormat::Bvh : ClipFormat::Acclaim;
    if (path != "-")
        return loadClip(path, options);

    if (!options.format)
        throw UsageError{"a clip read from standard input (-) needs --input-format amc|bvh"};
    if (*options.format == ClipFormat::Acclaim && asfPath.empty())
        throw UsageError{"an AMC clip read from standard input (-) needs --asf SKELETON.asf"};
    const std::string text{std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>()};
    if (std::cin.bad())
        throw std::runtime_error("cannot read the clip from standard input");
    return parseClip(text, kStdinName, *options.format, options);
}

} // namespace motioncuts::cli
