// SPDX-License-Identifier: MIT
#include "core/library/library_behaviours.h"

#include "core/engine/segmentation_engine.h"
#include "core/skeleton/interpolated_motion.h"

#include <algorithm>
#include <cmath>
#include <cctype>
#include <stdexcept>

namespace motioncuts {

std::vector<std::vector<int>> LibraryBehaviours::group(const std::vector<ClipSegments>& clips,
                                                       const BehaviourLabelParams& params, int maxSamples)
{
    if (maxSamples < 1)
        throw std::invalid_argument("LibraryBehaviours::group: maxSamples must be positive");
    std::vector<std::vector<int>> labels(clips.size());
    // Layouts in order of their first clip.
    std::vector<std::string> layouts;
    for (const ClipSegments& clip : clips)
        if (std::find(layouts.begin(), layouts.end(), clip.layout) == layouts.end())
            layouts.push_back(clip.layout);
    int nextLabel = 0;
    for (const std::string& layout : layouts) {
        std::vector<SegmentRows> segments;
        std::vector<size_t> owner; // clip of each segment
        for (size_t c = 0; c < clips.size(); ++c) {
            if (clips[c].layout != layout)
                continue;
            const ClipSegments& clip = clips[c];
            if (!clip.features)
                throw std::invalid_argument("LibraryBehaviours::group: clip " + std::to_string(c + 1) + " has no features");
            const int end = clip.endRow < 0 ? int(clip.features->rows()) : clip.endRow;
            if (clip.firstRow < 0 || end > clip.features->rows() || clip.firstRow >= end)
                throw std::invalid_argument("LibraryBehaviours::group: clip " + std::to_string(c + 1) + " rows "
                                            + std::to_string(clip.firstRow) + ".." + std::to_string(end)
                                            + " are not a range of its features");
            for (size_t k = 0; k < clip.cuts.size(); ++k)
                if (clip.cuts[k] <= (k ? clip.cuts[k - 1] : clip.firstRow) || clip.cuts[k] >= end)
                    throw std::invalid_argument("LibraryBehaviours::group: clip " + std::to_string(c + 1) + " cut "
                                                + std::to_string(clip.cuts[k]) + " is not inside its rows "
                                                + std::to_string(clip.firstRow) + ".." + std::to_string(end)
                                                + " after the previous cut");
            for (size_t s = 0; s <= clip.cuts.size(); ++s) {
                segments.push_back({clip.features.get(), s ? clip.cuts[s - 1] : clip.firstRow,
                                    s < clip.cuts.size() ? clip.cuts[s] : end});
                owner.push_back(c);
            }
        }
        BehaviourLabelParams p = params;
        const int affordable = std::max(8, maxSamples / std::max<int>(1, int(segments.size())));
        p.framesPerSegment = std::min(params.framesPerSegment, affordable);
        const std::vector<int> grouped = groupSegments(segments, p);
        const int used = grouped.empty() ? 0 : *std::max_element(grouped.begin(), grouped.end()) + 1;
        for (size_t s = 0; s < grouped.size(); ++s)
            labels[owner[s]].push_back(nextLabel + grouped[s]);
        nextLabel += used;
    }
    return labels;
}

std::vector<std::vector<int>> LibraryBehaviours::groupClips(const std::vector<std::shared_ptr<const Clip>>& clips,
                                                            const std::vector<std::vector<int>>& sourceCuts,
                                                            const SegmentationParams& params,
                                                            const BehaviourLabelParams& labelParams,
                                                            const ProgressCallback& progress)
{
    if (clips.size() != sourceCuts.size())
        throw std::invalid_argument("LibraryBehaviours::groupClips: one cut list per clip");
    // Clips of one layout, in order of their first clip.
    std::vector<std::string> layoutOfClip;
    std::vector<std::string> layouts;
    for (const auto& clip : clips) {
        if (!clip || clip->motion.frameCount() == 0)
            throw std::invalid_argument("LibraryBehaviours::groupClips: every clip needs frames");
        layoutOfClip.push_back(layoutOf(clip->skeleton) + (clip->motion.anglesInDegrees ? "|deg|" : "|rad|")
                               + std::string(featureSetName(params.featureSet)));
        if (std::find(layouts.begin(), layouts.end(), layoutOfClip.back()) == layouts.end())
            layouts.push_back(layoutOfClip.back());
    }
    std::vector<ClipSegments> segments(clips.size());
    for (size_t l = 0; l < layouts.size(); ++l) {
        if (!reportProgress(progress, double(l) / double(layouts.size())))
            throw OperationCancelled{};
        std::vector<size_t> members;
        for (size_t c = 0; c < clips.size(); ++c)
            if (layoutOfClip[c] == layouts[l])
                members.push_back(c);
        // One motion of all members at the first one's rate: where each starts (source rows)
        // and how its frame numbers map onto the joined rows.
        const Clip& first = *clips[members[0]];
        std::shared_ptr<const Clip> joined = clips[members[0]];
        std::vector<int> startRow(members.size(), 0), rowCount(members.size(), 0);
        rowCount[0] = first.motion.frameCount();
        if (members.size() > 1) {
            auto all = std::make_shared<Clip>(first);
            for (size_t m = 1; m < members.size(); ++m) {
                const Clip& clip = *clips[members[m]];
                const Motion motion = clip.motion.fps == first.motion.fps
                                          ? clip.motion
                                          : interpolatedMotion(clip.skeleton, clip.motion, 0, clip.motion.frameCount() - 1,
                                                               first.motion.fps);
                startRow[m] = all->motion.frameCount();
                rowCount[m] = motion.frameCount();
                all->motion.values.insert(all->motion.values.end(), motion.values.begin(), motion.values.end());
            }
            joined = all;
        }
        SegmentationEngine engine(joined, SegmentationEngine::Caching::OneShot);
        const std::shared_ptr<const FeatureMatrix> features = engine.features(params);
        const auto rows = std::shared_ptr<const Eigen::MatrixXd>(features, &features->values);
        // The first working row taken at or after joined source row `source`.
        auto workingRow = [&](long long source) {
            return int(std::lower_bound(features->sourceRows.begin(), features->sourceRows.end(), source)
                       - features->sourceRows.begin());
        };
        const int trim = members.size() > 1 ? int(std::lround(params.featureWindowSeconds * features->fps / 2.0)) : 0;
        for (size_t m = 0; m < members.size(); ++m) {
            const Clip& clip = *clips[members[m]];
            const double scale = first.motion.fps / clip.motion.fps; // joined rows per source row
            ClipSegments& out = segments[members[m]];
            out.features = rows;
            out.layout = layouts[l];
            out.firstRow = workingRow(startRow[m]);
            out.endRow = workingRow((long long)startRow[m] + rowCount[m]);
            for (int cut : sourceCuts[members[m]]) {
                const long long source = startRow[m] + std::llround(double(cut - clip.motion.firstFrame) * scale);
                // Cuts closer than one working frame would leave an empty segment: keep them
                // increasing (the caller's cuts are increasing source frames).
                const int previous = out.cuts.empty() ? out.firstRow : out.cuts.back();
                out.cuts.push_back(std::max(previous + 1, workingRow(source)));
            }
            // Leave out the rows that mix this clip with its neighbour, where there is room.
            if (m > 0)
                out.firstRow = std::min(out.firstRow + trim, (out.cuts.empty() ? out.endRow : out.cuts.front()) - 1);
            if (m + 1 < members.size())
                out.endRow = std::max(out.endRow - trim, (out.cuts.empty() ? out.firstRow : out.cuts.back()) + 1);
        }
    }
    reportProgress(progress, 1.0);
    return group(segments, labelParams);
}

std::string LibraryBehaviours::layoutOf(const Skeleton& skeleton)
{
    std::string layout;
    for (const Joint& joint : skeleton.joints) {
        std::string name = joint.name;
        std::transform(name.begin(), name.end(), name.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
        layout += name + "(";
        for (Channel channel : joint.channels)
            layout += std::string(channelName(channel)) + " ";
        layout += ")";
    }
    return layout;
}

} // namespace motioncuts
