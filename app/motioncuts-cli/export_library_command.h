// SPDX-License-Identifier: MIT
#pragma once

#include "command.h"

#include <iosfwd>
#include <optional>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// `export-library FILE.mclib --out DIR ...`: every segment of a library as motion files.
struct ExportLibraryOptions {
    std::string libraryFile;
    std::string outFolder;
    std::string format;                   ///< amc, bvh, both; empty: each clip's own
    std::string nameTemplate = "{clip}_{index}_{label}";
    std::vector<std::string> behaviours;  ///< labels or names; empty: all
    bool recentre = false;
    int handles = 0;                      ///< source frames before and after each segment
    std::optional<double> fps;
    bool force = false;
};

/// Writes the files and manifest.csv/manifest.json; the closing line goes to `out`.
int runExportLibrary(const ExportLibraryOptions& options, std::ostream& out, std::ostream& err);

/// Declares `export-library` on `app`; the action runs it with the parsed options.
CommandAction addExportLibraryCommand(CLI::App& app);

} // namespace motioncuts::cli
