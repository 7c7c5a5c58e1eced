// SPDX-License-Identifier: MIT
// `batch`: segments every AMC under a folder on all cores. One result file per clip plus a
// summary CSV; clips whose result exists are skipped (resumable); a bad clip is reported
// and skipped. --shard I/N takes every N-th clip, so the same command runs as a cluster
// array job (one shard per task) writing into one output folder.
#include "batch_command.h"

#include "terminal_progress.h"

#include "core/engine/result_export.h"
#include "core/engine/segmentation_engine.h"
#include "core/io/atomic_file_writer.h"
#include "core/io/csv_writer.h"
#include "core/io/cuts_writer.h"
#include "core/library/clip_library.h"
#include "core/library/parallel_for.h"
#include "core/library/serial_task_queue.h"

#include <CLI/CLI.hpp>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <mutex>
#include <ostream>
#include <sstream>
#include <thread>

namespace fs = std::filesystem;

namespace motioncuts::cli {

namespace {

struct ClipOutcome {
    std::string clip;
    std::string status; ///< ok, skipped, error
    std::string detail; ///< error message or result file
    int frames = 0;
    int segments = 0;
    double seconds = 0.0;
};

std::pair<int, int> parseShard(const std::string& text)
{
    int index = 0, count = 0;
    char slash = 0;
    std::istringstream in(text);
    if (!(in >> index >> slash >> count) || slash != '/' || count < 1 || index < 0 || index >= count || !in.eof())
        throw UsageError{"--shard expects I/N with 0 <= I < N, got '" + text + "'"};
    return {index, count};
}

} // namespace

int runBatch(const BatchOptions& options, std::ostream& out, std::ostream& err)
{
    const fs::path input = options.inputFolder;
    const fs::path output = options.outFolder;
    if (!fs::is_directory(input))
        throw std::runtime_error(input.string() + ": not a folder");
    // A library's clips differ in length and content: what is not given is chosen per clip.
    const SegmentationParams params = options.segmentation.perClipParams();
    const auto [shardIndex, shardCount] = parseShard(options.shard);
    const int jobs = std::max(1, options.jobs.value_or(int(std::max(1u, std::thread::hardware_concurrency()))));

    // The scan a library uses too (ClipLibrary); an AMC without an ASF fails at its load below
    // with the loader's message, unless --asf names one.
    const ClipLibrary library = ClipLibrary::scan(input);
    std::vector<fs::path> mine;
    for (size_t i = 0; i < library.clips().size(); ++i)
        if (int(i % size_t(shardCount)) == shardIndex)
            mine.push_back(library.clips()[i].absolutePath);
    fs::create_directories(output);

    std::vector<ClipOutcome> outcomes(mine.size());
    size_t done = 0;
    std::mutex printMutex;
    TerminalProgress progress("batch", err, TerminalProgress::stderrIsTerminal());
    const auto started = std::chrono::steady_clock::now();
    auto finished = [&](const ClipOutcome& o) {
        std::lock_guard lock(printMutex);
        const size_t count = ++done;
        std::string line = "[" + std::to_string(count) + "/" + std::to_string(mine.size()) + "] " + o.status + ' ' + o.clip;
        if (o.status == "error")
            line += ": " + o.detail;
        progress.message(line, err);
        progress.update(double(count) / double(mine.size()));
    };
    auto secondsSince = [](std::chrono::steady_clock::time_point since) {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - since).count();
    };
    // The result files are written, flushed and renamed here, in the background, while the
    // workers go on to their next clips.
    SerialTaskQueue writes;
    parallelFor(mine.size(), jobs, [&](size_t i) {
        const fs::path relative = fs::relative(mine[i], input);
        fs::path result = output / relative;
        result.replace_extension(".json");
        ClipOutcome& o = outcomes[i];
        o.clip = relative.generic_string();
        o.detail = result.string();
        const auto t0 = std::chrono::steady_clock::now();
        try {
            if (fs::exists(result)) {
                o.status = "skipped";
            } else {
                const auto clip = std::make_shared<const Clip>(options.clip.load(mine[i].string()));
                SegmentationEngine engine(clip, SegmentationEngine::Caching::OneShot);
                const SegmentationResult r = engine.run(params);
                const Motion& m = clip->motion;
                o.seconds = secondsSince(t0);
                writes.post([&o, &finished, &secondsSince, result, frames = m.frameCount(), count = r.segmentCount(),
                             segments = toCutSegments(r, m.firstFrame, m.frameNumber(m.frameCount() - 1)),
                             description = describeResult(r, mine[i].string(), m.fps)] {
                    const auto w0 = std::chrono::steady_clock::now();
                    try {
                        fs::create_directories(result.parent_path());
                        writeCutsJson(result, segments, description);
                        o.status = "ok";
                        o.frames = frames;
                        o.segments = count;
                    } catch (const std::exception& e) {
                        o.status = "error";
                        o.detail = e.what();
                    }
                    o.seconds += secondsSince(w0);
                    finished(o);
                });
                return;
            }
        } catch (const std::exception& e) {
            o.status = "error";
            o.detail = e.what();
        }
        o.seconds = secondsSince(t0);
        finished(o);
    });
    writes.drain();
    progress.finish();

    // One summary per shard so that array tasks never write the same file; only shard 0
    // has the header, so `cat summary-*-of-N.csv` is one valid CSV.
    CsvWriter summary;
    if (shardIndex == 0)
        summary.add("clip").add("status").add("frames").add("segments").add("seconds").add("detail").endRow();
    int ok = 0, skipped = 0, failed = 0;
    for (const ClipOutcome& o : outcomes) {
        char seconds[32];
        std::snprintf(seconds, sizeof seconds, "%.3f", o.seconds);
        summary.add(o.clip).add(o.status).add(o.frames).add(o.segments).addRaw(seconds).add(o.detail).endRow();
        ok += o.status == "ok";
        skipped += o.status == "skipped";
        failed += o.status == "error";
    }
    const std::string summaryName = shardCount == 1 ? "summary.csv"
                                                    : "summary-" + std::to_string(shardIndex) + "-of-" + std::to_string(shardCount) + ".csv";
    AtomicFileWriter::writeFile(output / summaryName, summary.text(), /*overwrite=*/true);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    out << ok << " segmented, " << skipped << " already done, " << failed << " failed, in " << wall << " s with " << jobs
        << " jobs; summary " << (output / summaryName).string() << '\n';
    return failed ? ExitBadInput : ExitOk;
}

CommandAction addBatchCommand(CLI::App& app)
{
    auto options = std::make_shared<BatchOptions>();
    CLI::App* command = app.add_subcommand(
        "batch", "Segment every .amc and .bvh under a folder on all cores: one JSON cut list per clip and a summary CSV; "
                 "clips with a result are skipped, so an interrupted run resumes");
    command->add_option("folder", options->inputFolder, "Input folder, searched recursively")->required();
    command->add_option("-o,--out", options->outFolder, "Output folder: the cut lists mirror the input tree")->required();
    command->add_option("-j,--jobs", options->jobs, "Worker threads (default: one per core)");
    command->add_option("--shard", options->shard,
                        "I/N: take every N-th clip from the I-th, for cluster array jobs; writes summary-I-of-N.csv, "
                        "the header only in shard 0's, so the shards concatenate into one CSV")
        ->capture_default_str();
    options->segmentation.addAll(*command);
    options->clip.addTo(*command, /*singleClip=*/false);
    // The help of sigma and K tells batch's own default.
    command->get_option("--sigma")->description("Sigma in working frames (default: chosen per clip)");
    command->get_option("--k")->description("Number of segments (default: chosen per clip)");
    return [options](std::ostream& out, std::ostream& err) { return runBatch(*options, out, err); };
}

} // namespace motioncuts::cli
