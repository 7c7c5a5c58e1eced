// SPDX-License-Identifier: MIT
#include "core/library/library_exporter.h"

#include "core/io/atomic_file_set.h"
#include "core/io/clip_loader.h"
#include "core/io/clip_range_export.h"
#include "core/io/csv_writer.h"
#include "core/io/number_format.h"
#include "core/skeleton/interpolated_motion.h"
#include "core/skeleton/recentred_motion.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include <nlohmann/json.hpp>

namespace motioncuts {

namespace fs = std::filesystem;

namespace {

std::string labelNameOf(const LibraryState& state, const LibraryClipState& clip, int segment)
{
    if (size_t(segment) < clip.names.size() && !clip.names[size_t(segment)].empty())
        return clip.names[size_t(segment)];
    if (size_t(segment) < clip.labels.size()) {
        const int label = clip.labels[size_t(segment)];
        const auto it = state.behaviours.find(label);
        return it != state.behaviours.end() && !it->second.empty() ? it->second : "behaviour" + std::to_string(label);
    }
    return "segment";
}

// Rows firstRow..lastRow of `motion` as a motion of their own (source frame numbers kept).
Motion slice(const Motion& motion, int firstRow, int lastRow)
{
    Motion out = motion;
    out.firstFrame = motion.frameNumber(firstRow);
    out.values.assign(motion.values.begin() + std::ptrdiff_t(size_t(firstRow) * size_t(motion.channelCount)),
                      motion.values.begin() + std::ptrdiff_t(size_t(lastRow + 1) * size_t(motion.channelCount)));
    return out;
}

std::vector<ExportFormat> formatsFor(LibraryExportOptions::Format format, const Clip& clip)
{
    switch (format) {
    case LibraryExportOptions::Format::Source:
        return {clip.format == ClipFormat::Bvh ? ExportFormat::Bvh : ExportFormat::Amc};
    case LibraryExportOptions::Format::Amc:
        if (clip.format == ClipFormat::Bvh)
            throw std::invalid_argument(clip.motionPath + ": a BVH clip cannot be exported as AMC (an ASF bone's "
                                                          "children all start at its end; a BVH joint's anywhere); use BVH");
        return {ExportFormat::Amc};
    case LibraryExportOptions::Format::Bvh:
        return {ExportFormat::Bvh};
    case LibraryExportOptions::Format::Both:
        if (clip.format == ClipFormat::Bvh)
            throw std::invalid_argument(clip.motionPath + ": a BVH clip cannot be exported as AMC; use BVH");
        return {ExportFormat::Amc, ExportFormat::Bvh};
    }
    return {};
}

std::string manifestCsv(const std::vector<LibraryExportEntry>& entries)
{
    CsvWriter csv;
    csv.add("clip").add("segment").add("start").add("end").add("first_written").add("last_written").add("label");
    csv.add("label_name").add("files").add("fps").add("frames").endRow();
    for (const LibraryExportEntry& e : entries) {
        std::string files;
        for (const fs::path& f : e.files)
            files += (files.empty() ? "" : ";") + f.generic_string();
        csv.add(e.clip).add(e.segment).add(e.startFrame).add(e.endFrame).add(e.firstWrittenFrame).add(e.lastWrittenFrame);
        csv.add(e.label).add(e.labelName).add(files).addRaw(shortestText(e.fps)).add(e.frames).endRow();
    }
    return csv.text();
}

std::string manifestJson(const std::vector<LibraryExportEntry>& entries)
{
    using Json = nlohmann::ordered_json;
    Json segments = Json::array();
    for (const LibraryExportEntry& e : entries) {
        Json files = Json::array();
        for (const fs::path& f : e.files)
            files.push_back(f.generic_string());
        segments.push_back(Json{{"clip", e.clip},
                                {"segment", e.segment},
                                {"start", e.startFrame},
                                {"end", e.endFrame},
                                {"first_written", e.firstWrittenFrame},
                                {"last_written", e.lastWrittenFrame},
                                {"label", e.label},
                                {"label_name", e.labelName},
                                {"files", files},
                                {"fps", e.fps},
                                {"frames", e.frames}});
    }
    return Json{{"segments", segments}}.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

} // namespace

std::string LibraryExporter::sanitisedFileName(const std::string& name)
{
    std::string out;
    for (unsigned char c : name)
        out += (c < 0x20 || c == 0x7f || std::string_view("/\\:*?\"<>| ,;").find(char(c)) != std::string_view::npos) ? '_'
                                                                                                           : char(c);
    // A leading dot would hide the file; "." and ".." are not names.
    for (char& c : out) {
        if (c != '.')
            break;
        c = '_';
    }
    return out.empty() ? "_" : out;
}

std::string LibraryExporter::fileStem(const std::string& nameTemplate, const std::string& clip, int index, int segmentCount,
                                      const std::string& label, int start, int end)
{
    const int digits = std::max(2, int(std::to_string(std::max(1, segmentCount)).size()));
    std::string number = std::to_string(index);
    number.insert(0, size_t(std::max(0, digits - int(number.size()))), '0');
    std::string out;
    for (size_t i = 0; i < nameTemplate.size(); ++i) {
        if (nameTemplate[i] != '{') {
            out += nameTemplate[i];
            continue;
        }
        const size_t close = nameTemplate.find('}', i);
        if (close == std::string::npos)
            throw std::invalid_argument("the name template '" + nameTemplate + "' has a '{' without its '}' at character "
                                        + std::to_string(i + 1));
        const std::string key = nameTemplate.substr(i + 1, close - i - 1);
        if (key == "clip")
            out += clip;
        else if (key == "index")
            out += number;
        else if (key == "label")
            out += label;
        else if (key == "start")
            out += std::to_string(start);
        else if (key == "end")
            out += std::to_string(end);
        else
            throw std::invalid_argument("unknown placeholder {" + key + "} in the name template '" + nameTemplate
                                        + "'; expected {clip}, {index}, {label}, {start} or {end}");
        i = close;
    }
    if (out.empty())
        throw std::invalid_argument("the name template '" + nameTemplate + "' gives an empty file name");
    return sanitisedFileName(out);
}

std::vector<LibraryExportEntry> LibraryExporter::exportLibrary(const LibraryState& state, const LibraryExportOptions& options,
                                                               const ProgressCallback& progress)
{
    if (options.handleFrames < 0)
        throw std::invalid_argument("handles must be 0 or more frames, got " + std::to_string(options.handleFrames));
    if (options.fps && (!(*options.fps > 0.0) || !std::isfinite(*options.fps)))
        throw std::invalid_argument("the export rate must be a positive number of frames per second");
    fileStem(options.nameTemplate, "clip", 1, 1, "label", 1, 1); // a bad template fails before any work

    // What to write: segments of clips that have a result, in library order.
    struct Work {
        const LibraryClipState* clip;
        int segment;
    };
    std::vector<Work> work;
    for (const LibraryClipState& clip : state.clips) {
        if (clip.status != LibraryClipStatus::Segmented && clip.status != LibraryClipStatus::HandEdited)
            continue;
        for (size_t c = 0; c < clip.cuts.size(); ++c)
            if (clip.cuts[c] <= (c ? clip.cuts[c - 1] : clip.firstFrame) || clip.cuts[c] > clip.firstFrame + clip.frames - 1)
                throw std::invalid_argument(clip.relativePath + ": cut " + std::to_string(clip.cuts[c])
                                            + " is not inside the clip after the previous cut");
        for (int s = 0; s < clip.segmentCount(); ++s) {
            const int label = size_t(s) < clip.labels.size() ? clip.labels[size_t(s)] : -1;
            if (!options.behaviours || options.behaviours->count(label))
                work.push_back({&clip, s});
        }
    }

    std::error_code ec;
    fs::create_directories(options.outFolder, ec);
    if (ec)
        throw std::runtime_error("cannot create output folder '" + options.outFolder.string() + "': " + ec.message());
    AtomicFileSet files(options.overwrite);
    std::vector<LibraryExportEntry> entries;
    std::map<fs::path, std::string> owner; // motion file -> the segment that claimed it
    const LibraryClipState* loadedFor = nullptr;
    Clip clip;
    for (size_t w = 0; w < work.size(); ++w) {
        if (!reportProgress(progress, double(w) / double(work.size())))
            throw OperationCancelled{};
        const LibraryClipState& record = *work[w].clip;
        const int s = work[w].segment;
        if (loadedFor != &record) {
            ClipLoadOptions load;
            if (record.fps > 0.0)
                load.amcFps = record.fps;
            clip = loadClip((fs::path(state.folder) / record.relativePath).string(), load);
            loadedFor = &record;
            if (clip.motion.frameCount() != record.frames || clip.motion.firstFrame != record.firstFrame)
                throw std::runtime_error(clip.motionPath + " has frames " + std::to_string(clip.motion.firstFrame) + " to "
                                         + std::to_string(clip.motion.firstFrame + clip.motion.frameCount() - 1)
                                         + " but was segmented with " + std::to_string(record.firstFrame) + " to "
                                         + std::to_string(record.firstFrame + record.frames - 1)
                                         + "; segment the library again");
        }
        const std::vector<ExportFormat> formats = formatsFor(options.format, clip);
        LibraryExportEntry entry;
        entry.clip = record.relativePath;
        entry.segment = s + 1;
        entry.startFrame = record.segmentFirstFrame(s);
        entry.endFrame = record.segmentLastFrame(s);
        entry.label = size_t(s) < record.labels.size() ? record.labels[size_t(s)] : -1;
        entry.labelName = labelNameOf(state, record, s);
        const int lastFrame = clip.motion.firstFrame + clip.motion.frameCount() - 1;
        entry.firstWrittenFrame = std::max(clip.motion.firstFrame, entry.startFrame - options.handleFrames);
        entry.lastWrittenFrame = std::min(lastFrame, entry.endFrame + options.handleFrames);

        Clip written;
        written.skeleton = clip.skeleton;
        written.format = clip.format;
        written.skeletonPath = clip.skeletonPath;
        written.motionPath = clip.motionPath;
        written.motion = slice(clip.motion, entry.firstWrittenFrame - clip.motion.firstFrame,
                               entry.lastWrittenFrame - clip.motion.firstFrame);
        // Recentred before resampling, at the segment's own first frame (not its handle's).
        if (options.recentre) {
            const Motion atStart = slice(written.motion, entry.startFrame - entry.firstWrittenFrame,
                                         entry.startFrame - entry.firstWrittenFrame);
            const Motion shifted = recentredMotion(clip.skeleton, atStart);
            for (int c = 0; c < written.motion.channelCount; ++c) {
                const double delta = shifted.values[size_t(c)] - atStart.values[size_t(c)];
                if (delta != 0.0)
                    for (int row = 0; row < written.motion.frameCount(); ++row)
                        written.motion.values[size_t(row) * size_t(written.motion.channelCount) + size_t(c)] += delta;
            }
        }
        if (options.fps)
            written.motion = interpolatedMotion(clip.skeleton, written.motion, 0, written.motion.frameCount() - 1, *options.fps);
        entry.fps = written.motion.fps;
        entry.frames = written.motion.frameCount();

        const std::string stem = fileStem(options.nameTemplate, fs::path(record.relativePath).stem().string(), s + 1,
                                          record.segmentCount(), entry.labelName, entry.startFrame, entry.endFrame);
        for (const ExportFormat format : formats) {
            const fs::path target = options.outFolder / (stem + (format == ExportFormat::Bvh ? ".bvh" : ".amc"));
            const std::string who = record.relativePath + " segment " + std::to_string(s + 1);
            if (const auto [it, fresh] = owner.emplace(target, who); !fresh)
                throw std::runtime_error("the name template '" + options.nameTemplate + "' gives " + target.string()
                                         + " to both " + it->second + " and " + who
                                         + "; add {clip}, {index} or {start} to tell them apart");
            ClipRangeExport::add(files, written, 0, written.motion.frameCount() - 1, target, format);
            entry.files.push_back(target.lexically_relative(options.outFolder));
            // Every AMC names its skeleton, which segments of one subject share.
            if (format == ExportFormat::Amc)
                entry.files.push_back(ClipRangeExport::asfTarget(written, target).lexically_relative(options.outFolder));
        }
        entries.push_back(std::move(entry));
    }
    files.add(options.outFolder / "manifest.csv", manifestCsv(entries));
    files.add(options.outFolder / "manifest.json", manifestJson(entries));
    if (!reportProgress(progress, 1.0))
        throw OperationCancelled{};
    files.commit();
    return entries;
}

} // namespace motioncuts
