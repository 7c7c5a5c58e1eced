// SPDX-License-Identifier: MIT
// motioncuts-cli export CLIP --range A:B [--range C:D ...] --out DIR [--format amc|bvh] [--export-units m|cm]
//                       [--export-fps F] [--asf FILE] [--force]
#include "export_command.h"

#include "terminal_progress.h"

#include "core/io/atomic_file_set.h"
#include "core/io/clip_range_export.h"
#include "core/skeleton/resampled_motion.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <charconv>
#include <filesystem>
#include <memory>
#include <ostream>
#include <sstream>
#include <stdexcept>

namespace motioncuts::cli {

namespace {

namespace fs = std::filesystem;

/// "A:B" -> (A, B); anything else is a usage error.
std::pair<int, int> parseRange(const std::string& text)
{
    const auto colon = text.find(':');
    auto parse = [&](std::string_view part, int& value) {
        const auto [end, ec] = std::from_chars(part.data(), part.data() + part.size(), value);
        return !part.empty() && ec == std::errc() && end == part.data() + part.size();
    };
    std::pair<int, int> range;
    if (colon == std::string::npos || !parse(std::string_view(text).substr(0, colon), range.first)
        || !parse(std::string_view(text).substr(colon + 1), range.second))
        throw UsageError{"--range expects FIRST:LAST frame numbers, e.g. 100:250; got '" + text + "'"};
    return range;
}

std::string formatFps(double fps)
{
    std::ostringstream text;
    text << fps << " fps";
    return text.str();
}

} // namespace

int runExport(const ExportOptions& options, std::ostream& out, std::ostream& err)
{
    if (options.ranges.empty())
        throw UsageError{"export needs at least one --range"};
    std::vector<std::pair<int, int>> ranges;
    for (const std::string& text : options.ranges)
        ranges.push_back(parseRange(text));
    const fs::path folder = options.outFolder;
    const bool force = options.force;

    const std::string& amcPath = options.clipPath;
    const Clip clip = options.clip.load(amcPath);
    const std::string format = !options.format.empty() ? options.format : clip.format == ClipFormat::Bvh ? "bvh" : "amc";
    if (format != "amc" && format != "bvh")
        throw UsageError{"--format must be amc or bvh, got '" + format + "'"};
    if (format == "amc" && clip.format == ClipFormat::Bvh)
        throw std::runtime_error(amcPath + ": an Acclaim ASF/AMC can only be written for a clip read from ASF/AMC (an"
                                 " ASF bone has one end where all its children start; a BVH joint's children may start"
                                 " anywhere); export it with --format bvh");
    if (!options.exportUnits.empty() && format != "bvh")
        throw UsageError{"--export-units applies to BVH exports (an AMC keeps its ASF's units)"};
    BvhWriteOptions bvh;
    bvh.overwrite = force;
    bvh.unit = options.exportUnits == "cm" ? BvhLengthUnit::Centimetres
             : options.exportUnits == "m"  ? BvhLengthUnit::Metres
                                            : BvhLengthUnit::Source;
    const Motion& motion = clip.motion;
    const int lastFrame = motion.firstFrame + motion.frameCount() - 1;
    const std::string stem = fs::path(amcPath).stem().string();
    auto targetOf = [&](std::pair<int, int> range) {
        return folder / (stem + "_" + std::to_string(range.first) + "-" + std::to_string(range.second) + "." + format);
    };
    // Every range is checked before anything is written, so a refused export writes nothing.
    for (const auto& [first, last] : ranges) {
        if (first > last)
            throw std::runtime_error("--range " + std::to_string(first) + ":" + std::to_string(last)
                                     + ": the first frame is after the last");
        if (first < motion.firstFrame || last > lastFrame)
            throw std::runtime_error("--range " + std::to_string(first) + ":" + std::to_string(last) + " is outside "
                                     + amcPath + ", which has frames " + std::to_string(motion.firstFrame) + " to "
                                     + std::to_string(lastFrame));
        if (!force && fs::exists(targetOf({first, last})))
            throw std::runtime_error(targetOf({first, last}).string() + " exists; pass --force to overwrite");
    }

    std::error_code ec;
    fs::create_directories(folder, ec);
    if (ec)
        throw std::runtime_error("cannot create output folder '" + folder.string() + "': " + ec.message());

    // All or nothing: every file is written under a temporary name first and renamed only
    // when all of them are complete, so a full disk never leaves half an export behind.
    AtomicFileSet files(force);
    std::vector<std::string> messages;
    TerminalProgress progress("export", err, TerminalProgress::stderrIsTerminal() && ranges.size() > 1);
    for (size_t i = 0; i < ranges.size(); ++i) {
        const auto [first, last] = ranges[i];
        const fs::path target = targetOf(ranges[i]);
        int firstRow = first - motion.firstFrame;
        int lastRow = last - motion.firstFrame;
        Clip resampled;
        const Clip* written = &clip;
        if (options.exportFps > 0.0) {
            resampled.skeleton = clip.skeleton;
            resampled.format = clip.format;
            resampled.skeletonPath = clip.skeletonPath;
            resampled.motion = resampledMotion(clip.motion, firstRow, lastRow, options.exportFps);
            written = &resampled;
            firstRow = 0;
            lastRow = resampled.motion.frameCount() - 1;
        }
        const std::string frames = std::to_string(lastRow - firstRow + 1) + " frames at " + formatFps(written->motion.fps);
        ClipRangeExport::add(files, *written, firstRow, lastRow, target,
                             format == "bvh" ? ExportFormat::Bvh : ExportFormat::Amc, bvh);
        if (format == "bvh")
            messages.push_back("wrote " + target.string() + " (" + frames + ")");
        else
            messages.push_back("wrote " + target.string() + " (" + frames + ") and "
                               + ClipRangeExport::asfTarget(clip, target).string());
        progress.update(double(i + 1) / double(ranges.size()));
    }
    files.commit();
    for (const std::string& message : messages)
        progress.message(message, out);
    progress.finish();
    return ExitOk;
}

CommandAction addExportCommand(CLI::App& app)
{
    auto options = std::make_shared<ExportOptions>();
    CLI::App* command = app.add_subcommand("export", "Write frame ranges of a clip as AMC (with its ASF) or BVH files");
    command->add_option("clip", options->clipPath, "The clip (.amc or .bvh; - reads it from standard input)")->required();
    command->add_option("--range", options->ranges,
                        "FIRST:LAST source frame numbers, inclusive; repeat for several files (CLIP_FIRST-LAST.amc)")
        ->required()
        ->expected(1)
        ->take_all();
    command->add_option("-o,--out", options->outFolder, "Output folder (created if missing)")->required();
    command->add_option("--format", options->format, "File format (default: the clip's own, amc or bvh)")
        ->check(CLI::IsMember({"amc", "bvh"}));
    command->add_option("--export-units", options->exportUnits,
                        "Length unit of a BVH export (default: a BVH clip's own unit; an AMC clip's BVH is in metres)")
        ->check(CLI::IsMember({"m", "cm"}));
    command->add_option("--export-fps", options->exportFps,
                        "Resample the export to this lower frame rate, keeping every n-th frame (e.g. 120 -> 30)")
        ->check(CLI::PositiveNumber);
    options->clip.addTo(*command);
    command->add_flag("--force", options->force, "Overwrite existing files");
    return [options](std::ostream& out, std::ostream& err) { return runExport(*options, out, err); };
}

} // namespace motioncuts::cli
