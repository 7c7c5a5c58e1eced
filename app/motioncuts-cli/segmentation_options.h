// SPDX-License-Identifier: MIT
#pragma once

#include "core/engine/segmentation_params.h"

#include <optional>
#include <string>

namespace CLI {
class App;
}

namespace motioncuts::cli {

/// The segmentation options shared by segment, batch, bench and evaluate: each is declared
/// once here and a command adds the groups it uses. Defaults are SegmentationParams' (the best
/// measured configuration: exact Ncut on windowed joint-angle features, sigma 10 s at 30 fps).
struct SegmentationOptions {
    std::optional<double> sigmaFrames;  ///< --sigma, in working frames
    std::optional<double> sigmaSeconds; ///< --sigma-seconds; wins over --sigma
    std::optional<int> k;               ///< -k/--k
    double workingFps = SegmentationParams{}.workingFps;
    double minSegmentSeconds = SegmentationParams{}.minSegmentSeconds;
    double windowSeconds = SegmentationParams{}.featureWindowSeconds;
    std::string method;   ///< empty: SegmentationParams' default
    std::string features; ///< empty: SegmentationParams' default
    bool noRefine = false;
    int behaviours = SegmentationParams{}.behaviours; ///< --behaviours; 0: chosen from the data
    bool automatic = false; ///< --auto: both sigma and K from the data
    bool autoSigma = false;
    bool autoK = false;

    void addSigma(CLI::App& command);     ///< --sigma, --sigma-seconds
    void addK(CLI::App& command);         ///< -k/--k
    void addWorkingFps(CLI::App& command); ///< --working-fps
    void addMinSegment(CLI::App& command); ///< --min-segment
    void addWindow(CLI::App& command);    ///< --window
    void addMethod(CLI::App& command);    ///< --method
    void addFeatures(CLI::App& command);  ///< --features
    void addAutomatic(CLI::App& command); ///< --auto, --auto-sigma, --auto-k
    void addRefine(CLI::App& command);    ///< --no-refine
    void addBehaviours(CLI::App& command); ///< --behaviours
    void addAll(CLI::App& command);       ///< every group above

    /// The sigma in working frames that was given (--sigma-seconds over --sigma), if any.
    std::optional<double> givenSigmaFrames() const;

    /// SegmentationParams' defaults with every given option applied. Throws UsageError for
    /// values that parsing did not check (callers may fill the struct by hand).
    SegmentationParams params() const;

    /// params() for many clips (batch, library): sigma and K that are not given are chosen
    /// per clip (as with --auto), since one fixed value does not fit every clip of a library.
    SegmentationParams perClipParams() const;
};

} // namespace motioncuts::cli
