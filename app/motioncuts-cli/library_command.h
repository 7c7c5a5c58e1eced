// SPDX-License-Identifier: MIT
#pragma once

#include "clip_options.h"
#include "command.h"
#include "segmentation_options.h"

#include <iosfwd>
#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// `library DIR [--out FILE.mclib] [-j N]`: segments every clip of DIR into a library file.
struct LibraryOptions {
    std::string folder;
    std::string outFile;       ///< empty: DIR/library.mclib
    std::optional<int> jobs;   ///< worker threads; none: one per core
    ClipOptions clip;
    /// Sigma and K that are not given are chosen per clip (SegmentationOptions::perClipParams).
    SegmentationOptions segmentation;
};

/// Per-clip lines go to `err`, the summary (clips, segments, behaviours) to `out`. Exit code 1
/// when a clip could not be segmented (the library file is written all the same).
int runLibrary(const LibraryOptions& options, std::ostream& out, std::ostream& err);

/// Declares `library` on `app`; the action runs it with the parsed options.
CommandAction addLibraryCommand(CLI::App& app);

} // namespace motioncuts::cli
