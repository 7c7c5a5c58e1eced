// SPDX-License-Identifier: MIT
#include "core/library/library_updater.h"

#include "core/engine/segmentation_engine.h"
#include "core/io/clip_loader.h"
#include "core/library/library_behaviours.h"
#include "core/library/parallel_for.h"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <memory>
#include <mutex>

namespace motioncuts {

namespace fs = std::filesystem;

bool LibraryUpdater::fileStamp(const fs::path& path, std::uintmax_t& size, std::int64_t& modifiedNanoseconds)
{
    std::error_code ec;
    size = fs::file_size(path, ec);
    if (ec)
        return false;
    const fs::file_time_type time = fs::last_write_time(path, ec);
    if (ec)
        return false;
    const auto system = std::chrono::file_clock::to_sys(time);
    modifiedNanoseconds = std::chrono::duration_cast<std::chrono::nanoseconds>(system.time_since_epoch()).count();
    return true;
}

namespace {

// `record` reduced to a clip that failed: only its path and file stamp remain.
void markFailed(LibraryClipState& record, const std::string& reason)
{
    LibraryClipState failed;
    failed.relativePath = record.relativePath;
    failed.fileSize = record.fileSize;
    failed.modifiedNanoseconds = record.modifiedNanoseconds;
    failed.status = LibraryClipStatus::Error;
    failed.error = reason;
    record = std::move(failed);
}

Clip defaultLoad(const LibraryClip& clip) { return loadClip(clip.absolutePath.string(), ClipLoadOptions{}); }

} // namespace

LibraryState LibraryUpdater::update(const ClipLibrary& scanned, const LibraryState& previous,
                                    const LibraryUpdateOptions& options, LibraryUpdateSummary* summaryOut)
{
    const auto load = options.load ? options.load : std::function<Clip(const LibraryClip&)>(defaultLoad);
    std::mutex reportMutex;
    auto report = [&](const std::string& clip, const std::string& outcome, const std::string& detail) {
        if (!options.report)
            return;
        std::lock_guard lock(reportMutex);
        options.report(clip, outcome, detail);
    };
    LibraryUpdateSummary summary;
    LibraryState state;
    state.folder = scanned.folder().string();

    // Decide per clip: keep what is current or hand-edited, segment the rest.
    std::vector<size_t> todo; // indices into state.clips (and scanned.clips())
    for (const LibraryClip& found : scanned.clips()) {
        LibraryClipState record;
        record.relativePath = found.relativePath;
        const bool stamped = fileStamp(found.absolutePath, record.fileSize, record.modifiedNanoseconds);
        const LibraryClipState* before = previous.find(found.relativePath);
        if (before && before->status == LibraryClipStatus::HandEdited) {
            const bool changed = !stamped || before->fileSize != record.fileSize
                                 || before->modifiedNanoseconds != record.modifiedNanoseconds;
            state.clips.push_back(*before);
            ++summary.handEdited;
            report(found.relativePath, "hand-edited", changed ? "the file changed since; its edited cuts are kept" : "");
            continue;
        }
        if (before && before->status == LibraryClipStatus::Segmented && stamped && before->fileSize == record.fileSize
            && before->modifiedNanoseconds == record.modifiedNanoseconds) {
            state.clips.push_back(*before);
            ++summary.unchanged;
            report(found.relativePath, "unchanged", "");
            continue;
        }
        todo.push_back(state.clips.size());
        state.clips.push_back(std::move(record));
    }
    // Hand-edited work is never dropped, even when its file went away.
    for (const LibraryClipState& before : previous.clips) {
        const bool present = std::any_of(scanned.clips().begin(), scanned.clips().end(),
                                         [&](const LibraryClip& c) { return c.relativePath == before.relativePath; });
        if (present)
            continue;
        if (before.status == LibraryClipStatus::HandEdited) {
            state.clips.push_back(before);
            ++summary.handEdited;
            report(before.relativePath, "hand-edited", "the file is gone; its edited cuts are kept");
        } else {
            ++summary.removed;
            report(before.relativePath, "removed", "");
        }
    }

    // The clips of each todo entry, by relative path.
    auto foundOf = [&](const std::string& relative) -> const LibraryClip& {
        return *std::find_if(scanned.clips().begin(), scanned.clips().end(),
                             [&](const LibraryClip& c) { return c.relativePath == relative; });
    };
    std::vector<std::shared_ptr<const Clip>> clips(state.clips.size());
    std::atomic<bool> cancelled{!reportProgress(options.progress, 0.0)};
    size_t finished = 0;
    auto finishedOne = [&] {
        std::lock_guard lock(reportMutex);
        if (!reportProgress(options.progress, double(++finished) / double(todo.size())))
            cancelled = true;
    };
    parallelFor(todo.size(), options.jobs, [&](size_t t) {
        if (cancelled)
            return; // the clips not started stay as they were
        LibraryClipState& record = state.clips[todo[t]];
        try {
            const auto clip = std::make_shared<const Clip>(load(foundOf(record.relativePath)));
            SegmentationEngine engine(clip, SegmentationEngine::Caching::OneShot);
            const SegmentationResult result = engine.run(options.params);
            record.frames = clip->motion.frameCount();
            record.firstFrame = clip->motion.firstFrame;
            record.fps = clip->motion.fps;
            record.skeletonName = clip->skeleton.name;
            record.status = LibraryClipStatus::Segmented;
            record.error.clear();
            record.cuts = result.cuts;
            record.labels = result.labels; // replaced by the library-wide grouping below
            record.params = result.params;
            record.ncutValue = result.ncutValue;
            clips[todo[t]] = clip; // kept for the grouping: no second read
            report(record.relativePath, "segmented", std::to_string(result.segmentCount()) + " segments");
        } catch (const std::exception& e) {
            markFailed(record, e.what());
            report(record.relativePath, "error", e.what());
        }
        finishedOne();
    });
    if (cancelled)
        throw OperationCancelled{};

    // Behaviours across every segmented clip; hand-edited ones keep their labels.
    int firstFree = 0;
    for (const LibraryClipState& c : state.clips)
        if (c.status == LibraryClipStatus::HandEdited)
            for (int label : c.labels)
                firstFree = std::max(firstFree, label + 1);
    std::vector<size_t> grouped;
    for (size_t i = 0; i < state.clips.size(); ++i) {
        if (state.clips[i].status != LibraryClipStatus::Segmented)
            continue;
        if (!clips[i]) {
            try {
                clips[i] = std::make_shared<const Clip>(load(foundOf(state.clips[i].relativePath)));
            } catch (const std::exception& e) {
                markFailed(state.clips[i], e.what());
                report(state.clips[i].relativePath, "error", e.what());
                continue;
            }
        }
        grouped.push_back(i);
    }
    std::vector<std::shared_ptr<const Clip>> groupClips;
    std::vector<std::vector<int>> groupCuts;
    for (size_t i : grouped) {
        groupClips.push_back(clips[i]);
        groupCuts.push_back(state.clips[i].cuts);
    }
    const std::vector<std::vector<int>> labels =
        LibraryBehaviours::groupClips(groupClips, groupCuts, options.params, options.behaviours);
    for (size_t g = 0; g < grouped.size(); ++g) {
        LibraryClipState& record = state.clips[grouped[g]];
        record.labels = labels[g];
        for (int& label : record.labels)
            label += firstFree;
    }

    // The table: names of hand-edited labels carry over; found behaviours are numbered.
    for (const LibraryClipState& c : state.clips) {
        if (c.status != LibraryClipStatus::Segmented && c.status != LibraryClipStatus::HandEdited)
            continue;
        for (int label : c.labels) {
            if (state.behaviours.count(label))
                continue;
            const auto old = previous.behaviours.find(label);
            state.behaviours[label] = c.status == LibraryClipStatus::HandEdited && old != previous.behaviours.end()
                                          ? old->second
                                          : "behaviour" + std::to_string(label);
        }
    }
    for (size_t i : grouped) {
        LibraryClipState& record = state.clips[i];
        record.names.clear();
        for (int label : record.labels)
            record.names.push_back(state.behaviours[label]);
    }
    summary.segmented = int(std::count_if(todo.begin(), todo.end(), [&](size_t i) {
        return state.clips[i].status == LibraryClipStatus::Segmented;
    }));
    summary.failed = int(std::count_if(state.clips.begin(), state.clips.end(),
                                       [](const LibraryClipState& c) { return c.status == LibraryClipStatus::Error; }));
    if (summaryOut)
        *summaryOut = summary;
    std::sort(state.clips.begin(), state.clips.end(),
              [](const LibraryClipState& a, const LibraryClipState& b) { return a.relativePath < b.relativePath; });
    return state;
}

} // namespace motioncuts
