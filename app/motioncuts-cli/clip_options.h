// SPDX-License-Identifier: MIT
#pragma once

#include "core/io/amc_reader.h"
#include "core/skeleton/clip.h"

#include <string>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// --asf and --fps: how every command that reads AMC clips reads them.
struct ClipOptions {
    std::string asfPath;                 ///< empty: the ASF found beside the AMC (findAsfFor)
    double fps = AmcReadOptions{}.fps;   ///< capture rate of the AMC, which does not store one

    /// Declares --asf and --fps on `command`; the parsed values land in this object.
    void addTo(CLI::App& command);

    /// Reads `amcPath` with these options. Bad files throw ParseError / std::runtime_error.
    Clip load(const std::string& amcPath) const;
};

} // namespace motioncuts::cli
