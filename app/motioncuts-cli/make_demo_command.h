// SPDX-License-Identifier: MIT
#pragma once

#include "command.h"

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// `make-demo --out DIR`: the generated demo clip (demo.asf, demo.amc, demo_groundtruth.csv).
struct MakeDemoOptions {
    std::string outFolder;
    bool force = false;
};

int runMakeDemo(const MakeDemoOptions& options, std::ostream& out);

/// Declares `make-demo` on `app`; the action runs it with the parsed options.
CommandAction addMakeDemoCommand(CLI::App& app);

} // namespace motioncuts::cli
