// SPDX-License-Identifier: MIT
#pragma once

#include "clip_options.h"
#include "command.h"
#include "segmentation_options.h"

#include <iosfwd>
#include <string>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// `segment CLIP.amc -o cuts.csv|cuts.json|-`: one clip's segmentation as a cut list.
struct SegmentOptions {
    std::string clipPath;
    ClipOptions clip;
    SegmentationOptions segmentation;
    std::string outPath;     ///< "-": standard output
    std::string format;      ///< csv or json; empty: from outPath's extension (csv for "-")
    std::string graphPath;   ///< --export-graph: the banded W for peers; empty: none
    bool force = false;
};

/// The cut list goes to `outPath` (or `out` for "-"); the one-line summary to `out`, or to
/// `err` when the cut list is on `out`.
int runSegment(const SegmentOptions& options, std::ostream& out, std::ostream& err);

/// Declares `segment` on `app`; the action runs it with the parsed options.
CommandAction addSegmentCommand(CLI::App& app);

} // namespace motioncuts::cli
