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

/// `batch DIR -o OUT`: every AMC under DIR segmented, one JSON cut list each plus a summary CSV.
struct BatchOptions {
    std::string inputFolder;
    std::string outFolder;
    std::optional<int> jobs;     ///< worker threads (at least 1); none: one per core
    std::string shard = "0/1";   ///< I/N: every N-th clip from the I-th
    ClipOptions clip;
    /// Sigma and K that are not given are chosen per clip (as with --auto): one fixed value
    /// does not fit every clip of a library.
    SegmentationOptions segmentation;
};

/// The per-clip lines go to `err`, the closing summary line to `out`.
int runBatch(const BatchOptions& options, std::ostream& out, std::ostream& err);

/// Declares `batch` on `app`; the action runs it with the parsed options.
CommandAction addBatchCommand(CLI::App& app);

} // namespace motioncuts::cli
