// SPDX-License-Identifier: MIT
#include "clip_options.h"

#include "core/io/clip_loader.h"
#include "core/skeleton/clip_conventions.h"

namespace motioncuts::cli {

Clip loadClipFrom(const Arguments& args, const std::string& amcPath)
{
    ClipLoadOptions options;
    options.amcFps = args.number("fps", 120.0);
    if (!(options.amcFps > 0.0))
        throw UsageError{"--fps must be positive"};
    options.skeletonPath = args.value("asf").value_or("");
    if (const auto units = args.value("units")) {
        options.metresPerUnit = metresPerUnitFromName(*units);
        if (!options.metresPerUnit)
            throw UsageError{"--units must be m, cm, in or mm"};
    }
    if (const auto up = args.value("up")) {
        options.up = upAxisFromName(*up);
        if (!options.up)
            throw UsageError{"--up must be y or z"};
    }
    return loadClip(amcPath, options);
}

SegmentationParams segmentationParamsFrom(const Arguments& args)
{
    SegmentationParams params;
    params.workingFps = args.number("working-fps", params.workingFps);
    if (!(params.workingFps > 0.0))
        throw UsageError{"--working-fps must be positive"};
    params.sigmaFrames = args.number("sigma", params.sigmaFrames);
    if (args.has("sigma-seconds"))
        params.sigmaFrames = args.number("sigma-seconds", 0.0) * params.workingFps;
    if (!(params.sigmaFrames > 0.0))
        throw UsageError{"sigma must be positive"};
    params.k = args.integer("k", params.k);
    if (params.k < 1)
        throw UsageError{"--k must be at least 1"};
    params.minSegmentSeconds = args.number("min-segment", params.minSegmentSeconds);
    if (!(params.minSegmentSeconds >= 0.0))
        throw UsageError{"--min-segment must be >= 0 seconds"};
    params.featureWindowSeconds = args.number("window", params.featureWindowSeconds);
    if (!(params.featureWindowSeconds > 0.0))
        throw UsageError{"--window must be a positive number of seconds"};
    if (const auto name = args.value("method")) {
        const auto method = methodFromName(*name);
        if (!method)
            throw UsageError{"unknown --method '" + *name + "' (spectral, exact, pca, ppca, gmm)"};
        params.method = *method;
    }
    if (const auto name = args.value("features")) {
        const auto set = featureSetFromName(*name);
        if (!set)
            throw UsageError{"unknown --features '" + *name + "' (root-distances, joint-angles, quaternions, windowed)"};
        params.featureSet = *set;
    }
    params.refineCuts = !args.has("no-refine");
    params.autoSigma = args.has("auto") || args.has("auto-sigma");
    params.autoK = args.has("auto") || args.has("auto-k");
    return params;
}

} // namespace motioncuts::cli
