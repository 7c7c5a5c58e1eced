// SPDX-License-Identifier: MIT
#pragma once

#include "clip_options.h"
#include "command.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// `export CLIP.amc --range A:B... --out DIR`: frame ranges of a clip as AMC (with its ASF) or BVH.
struct ExportOptions {
    std::string clipPath;
    std::vector<std::string> ranges; ///< "FIRST:LAST" source frame numbers, inclusive
    std::string outFolder;
    std::string format;              ///< amc or bvh; empty: the clip's own format
    std::string exportUnits;         ///< BVH length unit, m or cm; empty: a BVH clip's own (Acclaim: m)
    double exportFps = 0.0;          ///< > 0: resample to this lower rate (every n-th frame)
    ClipOptions clip;
    bool force = false;
};

int runExport(const ExportOptions& options, std::ostream& out, std::ostream& err);

/// Declares `export` on `app`; the action runs it with the parsed options.
CommandAction addExportCommand(CLI::App& app);

} // namespace motioncuts::cli
