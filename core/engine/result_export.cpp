// SPDX-License-Identifier: MIT
#include "core/engine/result_export.h"

#include "core/io/number_format.h"

#include <cmath>
#include <stdexcept>

namespace motioncuts {

std::string jsonNumber(double value) { return std::isfinite(value) ? shortestText(value) : std::string("null"); }

std::vector<CutSegment> toCutSegments(const SegmentationResult& result, int firstFrame, int lastFrame,
                                      const std::vector<std::string>& names)
{
    std::vector<CutSegment> segments;
    int start = firstFrame;
    for (size_t s = 0; s <= result.cuts.size(); ++s) {
        const int end = s < result.cuts.size() ? result.cuts[s] - 1 : lastFrame;
        if (end < start)
            throw std::invalid_argument("cuts are not increasing inside the clip range");
        std::string label;
        if (s < names.size())
            label = names[s];
        else
            label = "behaviour" + std::to_string(s < result.labels.size() ? result.labels[s] : int(s));
        segments.push_back({start, end, label});
        start = end + 1;
    }
    return segments;
}

JsonMetadata describeParams(const SegmentationParams& p)
{
    return {
        {"method", jsonQuoted(std::string(methodName(p.method)))},
        {"features", jsonQuoted(std::string(featureSetName(p.featureSet)))},
        {"working_fps", jsonNumber(p.workingFps)},
        {"sigma_frames", jsonNumber(p.sigmaFrames)},
        {"sigma_seconds", jsonNumber(p.sigmaSeconds())},
        {"k", std::to_string(p.k)},
        {"auto_sigma", p.autoSigma ? "true" : "false"},
        {"auto_k", p.autoK ? "true" : "false"},
        {"min_segment_seconds", jsonNumber(p.minSegmentSeconds)},
        {"feature_window_seconds", jsonNumber(p.featureWindowSeconds)},
        {"refine_cuts", p.refineCuts ? "true" : "false"},
        {"behaviours_requested", std::to_string(p.behaviours)},
    };
}

JsonMetadata describeResult(const SegmentationResult& result, const std::string& clipPath, double sourceFps)
{
    std::string cuts = "[";
    for (size_t i = 0; i < result.cuts.size(); ++i)
        cuts += (i ? "," : "") + std::to_string(result.cuts[i]);
    cuts += "]";
    // Behaviour id of each segment (segments that share one are the same behaviour).
    std::string labels = "[";
    for (size_t i = 0; i < result.labels.size(); ++i)
        labels += (i ? "," : "") + std::to_string(result.labels[i]);
    labels += "]";
    JsonMetadata metadata{{"clip", jsonQuoted(clipPath)}, {"source_fps", jsonNumber(sourceFps)}};
    const JsonMetadata params = describeParams(result.params);
    metadata.insert(metadata.end(), params.begin(), params.end());
    metadata.insert(metadata.end(), {
        {"labels", labels},
        {"ncut", jsonNumber(result.ncutValue)},
        {"status", jsonQuoted(statusName(result.status))},
        {"cuts", cuts},
        {"seconds", jsonNumber(result.seconds)},
    });
    return metadata;
}

} // namespace motioncuts
