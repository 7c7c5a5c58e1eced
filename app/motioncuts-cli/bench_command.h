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

/// `bench [CLIP.amc | --splice DIR]`: per-stage and end-to-end timings of the pipeline.
struct BenchOptions {
    std::string clipPath;         ///< the clip, unless splicePath is given
    ClipOptions clip;
    SegmentationOptions segmentation; ///< sigma, K, working rate and features only
    int repeats = 5;              ///< each timing is the median of this many runs
    std::string splicePath;       ///< a folder of one subject's clips to splice into one long clip
    int frames = 60000;           ///< length of the splice
    std::string writeSplicePath;  ///< also write the splice as FILE.amc (and FILE.asf)
    bool baselines = false;       ///< time the PCA/PPCA/GMM baselines too
    bool skipSpectral = false;    ///< skip the paper's solver (slow on long clips)
    bool json = false;            ///< a JSON object instead of the text table
};

int runBench(const BenchOptions& options, std::ostream& out);

/// Declares `bench` on `app`; the action runs it with the parsed options.
CommandAction addBenchCommand(CLI::App& app);

} // namespace motioncuts::cli
