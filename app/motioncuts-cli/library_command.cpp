// SPDX-License-Identifier: MIT
// `library`: segments every clip under a folder into a library file (.mclib), skipping clips
// that are unchanged since and never replacing hand-edited results, then groups the segments
// of all clips into behaviours and prints what the library holds.
#include "library_command.h"

#include "terminal_progress.h"

#include "core/library/clip_library.h"
#include "core/library/library_file.h"
#include "core/library/library_updater.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <memory>
#include <ostream>
#include <thread>

namespace fs = std::filesystem;

namespace motioncuts::cli {

namespace {

std::string seconds(double value)
{
    char text[32];
    std::snprintf(text, sizeof text, "%.1f", value);
    return text;
}

} // namespace

int runLibrary(const LibraryOptions& options, std::ostream& out, std::ostream& err)
{
    const fs::path folder = options.folder;
    const ClipLibrary scanned = ClipLibrary::scan(folder); // "DIR: not a folder"
    const fs::path file = options.outFile.empty() ? folder / "library.mclib" : fs::path(options.outFile);
    std::error_code ec;
    const LibraryState previous = fs::exists(file, ec) ? LibraryFile::read(file) : LibraryState{};

    LibraryUpdateOptions update;
    update.params = options.segmentation.perClipParams();
    update.behaviours.behaviours = update.params.behaviours;
    update.jobs = std::max(1, options.jobs.value_or(int(std::max(1u, std::thread::hardware_concurrency()))));
    update.load = [&](const LibraryClip& clip) { return options.clip.load(clip.absolutePath.string()); };
    TerminalProgress progress("library", err, TerminalProgress::stderrIsTerminal());
    size_t done = 0;
    const size_t total = scanned.clips().size();
    update.report = [&](const std::string& clip, const std::string& outcome, const std::string& detail) {
        std::string line = "[" + std::to_string(++done) + "/" + std::to_string(std::max(total, done)) + "] " + outcome + ' ' + clip;
        if (!detail.empty())
            line += ": " + detail;
        progress.message(line, err);
        progress.update(double(std::min(done, total)) / double(std::max<size_t>(1, total)));
    };
    LibraryUpdateSummary summary;
    LibraryState state = LibraryUpdater::update(scanned, previous, update, &summary);
    // Relative paths start at the folder as it was named; the file keeps it absolute, so the
    // library can be exported from anywhere.
    state.folder = fs::absolute(folder).lexically_normal().string();
    if (state.folder.size() > 1 && state.folder.back() == '/')
        state.folder.pop_back(); // "DIR/" names the same folder as "DIR"
    LibraryFile::write(file, state, {/*overwrite=*/true});
    progress.finish();

    // What the library holds: clips, segments, and each behaviour's count and duration.
    struct Tally {
        int segments = 0;
        double seconds = 0.0;
    };
    std::map<int, Tally> behaviours;
    int segments = 0;
    for (const LibraryClipState& clip : state.clips) {
        if (clip.status != LibraryClipStatus::Segmented && clip.status != LibraryClipStatus::HandEdited)
            continue;
        segments += clip.segmentCount();
        for (int s = 0; s < clip.segmentCount(); ++s) {
            Tally& t = behaviours[size_t(s) < clip.labels.size() ? clip.labels[size_t(s)] : -1];
            ++t.segments;
            if (clip.fps > 0.0)
                t.seconds += (clip.segmentLastFrame(s) - clip.segmentFirstFrame(s) + 1) / clip.fps;
        }
    }
    out << state.clips.size() << " clips (" << summary.segmented << " segmented, " << summary.unchanged << " unchanged, "
        << summary.handEdited << " hand-edited, " << summary.failed << " failed), " << segments << " segments, "
        << behaviours.size() << " behaviours; library " << file.string() << '\n';
    for (const auto& [label, tally] : behaviours) {
        const auto name = state.behaviours.find(label);
        out << "  " << label << ' ' << (name == state.behaviours.end() ? std::string("(unlabelled)") : name->second) << ": "
            << tally.segments << (tally.segments == 1 ? " segment, " : " segments, ") << seconds(tally.seconds) << " s\n";
    }
    return summary.failed ? ExitBadInput : ExitOk;
}

CommandAction addLibraryCommand(CLI::App& app)
{
    auto options = std::make_shared<LibraryOptions>();
    CLI::App* command = app.add_subcommand(
        "library", "Segment every .amc and .bvh under a folder into a library file and group the segments of all clips "
                   "into behaviours; unchanged clips are skipped and hand-edited results kept");
    command->add_option("folder", options->folder, "The library folder, searched recursively")->required();
    command->add_option("-o,--out", options->outFile, "The library file to write or update (default: FOLDER/library.mclib)");
    command->add_option("-j,--jobs", options->jobs, "Worker threads (default: one per core)")->check(CLI::PositiveNumber);
    options->segmentation.addAll(*command);
    options->clip.addTo(*command, /*singleClip=*/false);
    command->get_option("--sigma")->description("Sigma in working frames (default: chosen per clip)");
    command->get_option("--k")->description("Number of segments (default: chosen per clip)");
    return [options](std::ostream& out, std::ostream& err) { return runLibrary(*options, out, err); };
}

} // namespace motioncuts::cli
