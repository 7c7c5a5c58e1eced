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

/// `evaluate-splices CATALOGUE.csv...`: segmentation quality on seeded splices of clips that
/// each hold one behaviour (a catalogue per data set), whose behaviour changes are known cuts.
struct EvaluateSplicesOptions {
    std::vector<std::string> catalogues; ///< clip,skeleton,behaviour,reason lists, one data set each
    std::string root = ".";            ///< folder the catalogues' paths are relative to
    int seed = 1;
    int count = 20;                    ///< splices per data set
    std::string behavioursPerSplice = "3-6"; ///< M, or A-B for a random count in [A, B]
    double recurrence = 0.3;           ///< chance a run repeats an earlier behaviour (labels must group them)
    int librarySize = 0;               ///< > 0: also score library-wide labels over this many splices at a time
    std::vector<double> libraryThresholds = {0.05, 0.1, 0.15, 0.2, 0.3, 0.5}; ///< the library rows' merge thresholds
    std::vector<double> mergeThresholds; ///< extra rows: the default's labels at these merge thresholds
    double minRunSeconds;              ///< takes of one behaviour glued to at least this (BehaviourSpliceOptions' default)
    double maxTakeSeconds;             ///< a longer take gives a random excerpt this long
    double fadeSeconds;                ///< cross-fade at each junction (SpliceOptions' default)
    std::vector<double> tolerances = {0.5, 1.0, 2.0}; ///< F1 columns, seconds
    std::vector<double> windowSeconds; ///< one row group per window (default: the engine's)
    std::vector<double> sigmaSeconds;  ///< the fixed-sigma rows (default: the engine's sigma)
    SegmentationOptions segmentation;  ///< the minimum segment only
    std::string kRule;                 ///< separation or penalised; empty: SuggestionOptions' default
    double kThreshold;                 ///< SuggestionOptions' default
    std::vector<double> autoSigmas;    ///< candidate sigmas of automatic sigma; empty: the default list
    std::vector<std::string> objectives; ///< extra exact rows per DP objective
    bool sweep = false;                ///< a grid of automatic-K rules and thresholds
    bool noBaselines = false;          ///< skip the paper's method and Barbič's baselines
    bool noAuto = false;
    bool unrefined = false;            ///< add the default without cut refinement
    bool verbose = false;

    EvaluateSplicesOptions();
};

int runEvaluateSplices(const EvaluateSplicesOptions& options, std::ostream& out);

/// Declares `evaluate-splices` on `app`; the action runs it with the parsed options.
CommandAction addEvaluateSplicesCommand(CLI::App& app);

} // namespace motioncuts::cli
