// SPDX-License-Identifier: MIT
#pragma once

#include "command.h"
#include "segmentation_options.h"

#include <iosfwd>
#include <string>
#include <vector>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// `evaluate-splices DIR...`: segmentation quality on seeded random splices of each subject
/// folder's clips, whose junctions are known cuts.
struct EvaluateSplicesOptions {
    std::vector<std::string> folders;  ///< one subject each: an ASF and its AMC clips
    int seed = 1;
    int count = 10;                    ///< splices per folder
    std::string clipsPerSplice = "4";  ///< M, or A-B for a random count in [A, B]
    int maxFrames = 1000;              ///< longer clips are left out
    double fadeSeconds;                ///< cross-fade at each junction (SpliceOptions' default)
    std::vector<double> windowSeconds; ///< one row group per window (default: the engine's)
    std::vector<double> sigmaSeconds = {5.0, 15.0}; ///< the fixed-sigma rows
    SegmentationOptions segmentation;  ///< the minimum segment only
    std::string kRule;                 ///< separation or penalised; empty: SuggestionOptions' default
    double kThreshold;                 ///< SuggestionOptions' default
    std::vector<double> autoSigmas;    ///< candidate sigmas of automatic sigma; empty: the default list
    std::vector<std::string> objectives; ///< exact rows per DP objective instead of the engine's
    bool sweep = false;                ///< a grid of automatic-K rules and thresholds
    bool noBaselines = false;
    bool noAuto = false;
    bool verbose = false;

    EvaluateSplicesOptions();
};

int runEvaluateSplices(const EvaluateSplicesOptions& options, std::ostream& out);

/// Declares `evaluate-splices` on `app`; the action runs it with the parsed options.
CommandAction addEvaluateSplicesCommand(CLI::App& app);

} // namespace motioncuts::cli
