// SPDX-License-Identifier: MIT
#include "segmentation_options.h"

#include "command.h"

#include <CLI/CLI.hpp>

#include <vector>

namespace motioncuts::cli {

namespace {

std::vector<std::string> methodNames()
{
    std::vector<std::string> names;
    for (Method m : {Method::Spectral, Method::Exact, Method::Pca, Method::Ppca, Method::Gmm})
        names.emplace_back(methodName(m));
    return names;
}

std::vector<std::string> featureSetNames()
{
    std::vector<std::string> names;
    for (FeatureSet f : {FeatureSet::RootDistances, FeatureSet::JointAngles, FeatureSet::Quaternions, FeatureSet::Windowed})
        names.emplace_back(featureSetName(f));
    return names;
}

} // namespace

void SegmentationOptions::addSigma(CLI::App& command)
{
    const SegmentationParams defaults;
    command.add_option("--sigma", sigmaFrames, "Temporal proximity sigma in working frames (default "
                                                   + std::to_string(int(defaults.sigmaFrames)) + ")")
        ->check(CLI::PositiveNumber);
    command.add_option("--sigma-seconds", sigmaSeconds, "Sigma in seconds instead (wins over --sigma)")->check(CLI::PositiveNumber);
}

void SegmentationOptions::addK(CLI::App& command)
{
    command.add_option("-k,--k", k, "Number of segments (default " + std::to_string(SegmentationParams{}.k) + ")")
        ->check(CLI::PositiveNumber);
}

void SegmentationOptions::addWorkingFps(CLI::App& command)
{
    command.add_option("--working-fps", workingFps, "Rate the clip is resampled to before segmenting (frames per second)")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
}

void SegmentationOptions::addMinSegment(CLI::App& command)
{
    command.add_option("--min-segment", minSegmentSeconds, "Shortest segment the Ncut solvers may report, in seconds")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
}

void SegmentationOptions::addWindow(CLI::App& command)
{
    command.add_option("--window", windowSeconds, "Width of the windowed features' mean/spread window, in seconds")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
}

void SegmentationOptions::addMethod(CLI::App& command)
{
    command.add_option("--method", method, "Segmentation method")
        ->check(CLI::IsMember(methodNames()))
        ->default_str(std::string(methodName(SegmentationParams{}.method)));
}

void SegmentationOptions::addFeatures(CLI::App& command)
{
    command.add_option("--features", features, "Per-frame feature set")
        ->check(CLI::IsMember(featureSetNames()))
        ->default_str(std::string(featureSetName(SegmentationParams{}.featureSet)));
}

void SegmentationOptions::addAutomatic(CLI::App& command)
{
    command.add_flag("--auto", automatic, "Choose both sigma and K from the data");
    command.add_flag("--auto-sigma", autoSigma, "Choose sigma from the data (--sigma is then ignored)");
    command.add_flag("--auto-k", autoK, "Choose K from the data (--k is then ignored)");
}

void SegmentationOptions::addRefine(CLI::App& command)
{
    command.add_flag("--no-refine", noRefine, "Keep the windowed graph's cuts instead of re-placing them on the features over half the window");
}

void SegmentationOptions::addBehaviours(CLI::App& command)
{
    command.add_option("--behaviours", behaviours,
                       "Number of behaviour labels the segments are grouped into (0: chosen from the data)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
}

void SegmentationOptions::addAll(CLI::App& command)
{
    addSigma(command);
    addK(command);
    addMethod(command);
    addFeatures(command);
    addWindow(command);
    addWorkingFps(command);
    addMinSegment(command);
    addAutomatic(command);
    addRefine(command);
    addBehaviours(command);
}

std::optional<double> SegmentationOptions::givenSigmaFrames() const
{
    if (sigmaSeconds)
        return *sigmaSeconds * workingFps;
    return sigmaFrames;
}

SegmentationParams SegmentationOptions::params() const
{
    SegmentationParams p;
    p.workingFps = workingFps;
    if (!(p.workingFps > 0.0))
        throw UsageError{"--working-fps must be positive"};
    p.sigmaFrames = givenSigmaFrames().value_or(p.sigmaFrames);
    if (!(p.sigmaFrames > 0.0))
        throw UsageError{"sigma must be positive"};
    p.k = k.value_or(p.k);
    if (p.k < 1)
        throw UsageError{"--k must be at least 1"};
    p.minSegmentSeconds = minSegmentSeconds;
    if (!(p.minSegmentSeconds >= 0.0))
        throw UsageError{"--min-segment must be >= 0 seconds"};
    p.featureWindowSeconds = windowSeconds;
    if (!(p.featureWindowSeconds > 0.0))
        throw UsageError{"--window must be a positive number of seconds"};
    if (!method.empty()) {
        const auto m = methodFromName(method);
        if (!m)
            throw UsageError{"unknown --method '" + method + "'"};
        p.method = *m;
    }
    if (!features.empty()) {
        const auto f = featureSetFromName(features);
        if (!f)
            throw UsageError{"unknown --features '" + features + "'"};
        p.featureSet = *f;
    }
    p.refineCuts = !noRefine;
    if (behaviours < 0)
        throw UsageError{"--behaviours must be >= 0"};
    p.behaviours = behaviours;
    p.autoSigma = automatic || autoSigma;
    p.autoK = automatic || autoK;
    return p;
}

SegmentationParams SegmentationOptions::perClipParams() const
{
    SegmentationParams p = params();
    if (!givenSigmaFrames())
        p.autoSigma = true;
    if (!k)
        p.autoK = true;
    return p;
}

} // namespace motioncuts::cli
