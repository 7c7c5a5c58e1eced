// SPDX-License-Identifier: MIT
#pragma once

#include "clip_options.h"
#include "command.h"
#include "segmentation_options.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// `evaluate --gt FILE CLIP.amc...`: every method side by side against a ground truth.
struct EvaluateOptions {
    std::vector<std::string> clipPaths;
    std::string groundTruthPath;
    std::string trial;                ///< the ground truth's trial; empty: each clip's file stem
    ClipOptions clip;
    SegmentationOptions segmentation; ///< sigma, K, working rate, minimum segment, window
    bool sweepSigma = false;          ///< also precision/recall against sigma (the paper's Fig. 4)
    bool noAuto = false;              ///< skip the automatic sigma and K rows
    bool json = false;                ///< a JSON object instead of the text tables
};

int runEvaluate(const EvaluateOptions& options, std::ostream& out);

/// Declares `evaluate` on `app`; the action runs it with the parsed options.
CommandAction addEvaluateCommand(CLI::App& app);

} // namespace motioncuts::cli
