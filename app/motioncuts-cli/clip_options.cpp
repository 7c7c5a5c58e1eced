// SPDX-License-Identifier: MIT
#include "clip_options.h"

#include "command.h"

#include "core/io/clip_loader.h"

#include <CLI/CLI.hpp>

namespace motioncuts::cli {

void ClipOptions::addTo(CLI::App& command)
{
    command.add_option("--asf", asfPath, "Skeleton file of the clip (default: the .asf beside the .amc)");
    command.add_option("--fps", fps, "Capture rate of the AMC file in frames per second")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
}

Clip ClipOptions::load(const std::string& amcPath) const
{
    // Also checked here for callers that fill the struct without parsing.
    if (!(fps > 0.0))
        throw UsageError{"--fps must be positive"};
    AmcReadOptions options;
    options.fps = fps;
    return loadClip(amcPath, asfPath, options);
}

} // namespace motioncuts::cli
