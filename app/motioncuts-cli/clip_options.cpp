// SPDX-License-Identifier: MIT
#include "clip_options.h"

#include "command.h"

#include "core/io/clip_loader.h"
#include "core/skeleton/clip_conventions.h"

#include <CLI/CLI.hpp>

namespace motioncuts::cli {

void ClipOptions::addTo(CLI::App& command)
{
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
    return loadClip(path, options);
}

} // namespace motioncuts::cli
