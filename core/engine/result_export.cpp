// SPDX-License-Identifier: MIT
#include "core/engine/result_export.h"

#include "core/io/number_format.h"

#include <cmath>
#include <stdexcept>

namespace motioncuts {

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

JsonMetadata describeResult(const SegmentationResult& result, const std::string& clipPath, double sourceFps)
{
    const SegmentationParams& p = result.params;
    auto number = [](double v) { return std::isfinite(v) ? shortestText(v) : std::string("null"); };
    std::string cuts = "[";
    for (size_t i = 0; i < result.cuts.size(); ++i)
        cuts += (i ? "," : "") + std::to_string(result.cuts[i]);
    cuts += "]";
    // Behaviour id of each segment (segments that share one are the same behaviour).
    std::string labels = "[";
    for (size_t i = 0; i < result.labels.size(); ++i)
        labels += (i ? "," : "") + std::to_string(result.labels[i]);
    labels += "]";
    return {
        {"clip", jsonQuoted(clipPath)},
        {"source_fps", number(sourceFps)},
        {"method", jsonQuoted(std::string(methodName(p.method)))},
        {"features", jsonQuoted(std::string(featureSetName(p.featureSet)))},
        {"working_fps", number(p.workingFps)},
        {"sigma_frames", number(p.sigmaFrames)},
        {"sigma_seconds", number(p.sigmaSeconds())},
        {"k", std::to_string(p.k)},
        {"auto_sigma", p.autoSigma ? "true" : "false"},
        {"auto_k", p.autoK ? "true" : "false"},
        {"min_segment_seconds", number(p.minSegmentSeconds)},
        {"feature_window_seconds", number(p.featureWindowSeconds)},
        {"refine_cuts", p.refineCuts ? "true" : "false"},
        {"behaviours_requested", std::to_string(p.behaviours)},
        {"labels", labels},
        {"ncut", number(result.ncutValue)},
        {"status", jsonQuoted(statusName(result.status))},
        {"cuts", cuts},
        {"seconds", number(result.seconds)},
    };
}

} // namespace motioncuts
