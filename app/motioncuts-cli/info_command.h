// SPDX-License-Identifier: MIT
#pragma once

#include "clip_options.h"
#include "command.h"

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// `info CLIP.amc`: what is in a clip.
struct InfoOptions {
    std::string clipPath;
    ClipOptions clip;
    bool json = false; ///< a JSON object instead of the text report
};

int runInfo(const InfoOptions& options, std::ostream& out);

/// Declares `info` on `app`; the action runs it with the parsed options.
CommandAction addInfoCommand(CLI::App& app);

} // namespace motioncuts::cli
