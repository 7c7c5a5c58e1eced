// SPDX-License-Identifier: MIT
// motioncuts-cli segment CLIP.amc -o cuts.csv|cuts.json|- [segmentation options]
#include "segment_command.h"

#include "terminal_progress.h"

#include "core/engine/memory_estimate.h"
#include "core/engine/result_export.h"
#include "core/engine/segmentation_engine.h"
#include "core/io/atomic_file_writer.h"
#include "core/io/cuts_writer.h"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#endif

#include <filesystem>
#include <fstream>
#include <limits>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <system_error>

namespace motioncuts::cli {

namespace {

/// W for peers (tests/benchmarks/sklearn_peer.py): int32 N, int32 bandwidth, then the upper
/// band row by row as float32 (N * (bandwidth + 1) values, little-endian).
void writeGraph(const std::string& path, const BandedMatrix& W, bool overwrite)
{
    AtomicFileWriter file(path, overwrite);
    const std::int32_t header[2] = {W.size(), W.bandwidth()};
    file.write({reinterpret_cast<const char*>(header), sizeof header});
    file.write({reinterpret_cast<const char*>(W.upperRow(0)), W.memoryBytes()});
    file.commit();
}

/// One process, one segmentation: serve the big arrays (w and W are N x (band + 1) floats each,
/// 84 MB apiece for 86_01 at 120 fps) from a heap region marked for transparent huge pages.
/// Otherwise every 4 KB page of them is a separate first-touch fault: ~40k faults per array,
/// a fifth of the whole process on 86_01 at 120 fps. glibc serves allocations above 32 MB with
/// fresh mmaps that cannot be marked in advance, so mmap is turned off for this process and
/// the heap is grown once by the estimated need and marked MADV_HUGEPAGE (THP "madvise" mode;
/// a no-op where THP is off). Untouched reserve costs no memory; freed blocks stay in the heap
/// for reuse (no trimming) since the process ends right after. Results are not affected.
void preferHugePages(std::size_t bytes)
{
#if defined(__linux__) && defined(__GLIBC__) && defined(MADV_HUGEPAGE)
    constexpr std::size_t kHuge = std::size_t(2) << 20;
    mallopt(M_MMAP_MAX, 0);
    mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
    const std::size_t reserve = bytes + 4 * kHuge;
    char* block = static_cast<char*>(std::malloc(reserve));
    if (!block)
        return;
    const auto begin = (reinterpret_cast<std::uintptr_t>(block) + kHuge - 1) & ~std::uintptr_t(kHuge - 1);
    const auto end = (reinterpret_cast<std::uintptr_t>(block) + reserve) & ~std::uintptr_t(kHuge - 1);
    if (end > begin)
        (void)madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
    std::free(block);
#else
    (void)bytes;
#endif
}

/// A private temporary folder, removed with everything in it when destroyed.
class TemporaryFolder {
public:
    TemporaryFolder()
    {
        std::string pattern = (std::filesystem::temp_directory_path() / "motioncuts-XXXXXX").string();
        if (!::mkdtemp(pattern.data()))
            throw std::runtime_error("cannot create a temporary folder in " + std::filesystem::temp_directory_path().string());
        m_path = pattern;
    }
    ~TemporaryFolder()
    {
        std::error_code ec;
        std::filesystem::remove_all(m_path, ec);
    }
    TemporaryFolder(const TemporaryFolder&) = delete;
    TemporaryFolder& operator=(const TemporaryFolder&) = delete;
    const std::filesystem::path& path() const { return m_path; }

private:
    std::filesystem::path m_path;
};

/// csv or json, from --format and the file name; throws UsageError when neither tells or
/// they disagree.
std::string cutListFormat(const SegmentOptions& options)
{
    if (options.outPath == "-")
        return options.format.empty() ? "csv" : options.format;
    const std::string extension = std::filesystem::path(options.outPath).extension().string();
    const std::string named = extension == ".csv" ? "csv" : extension == ".json" ? "json" : "";
    if (named.empty() && options.format.empty())
        throw UsageError{"--out must end in .csv or .json (or give --format), got '" + options.outPath + "'"};
    if (!named.empty() && !options.format.empty() && named != options.format)
        throw UsageError{"--format " + options.format + " contradicts the file name '" + options.outPath + "'"};
    return named.empty() ? options.format : named;
}

} // namespace

int runSegment(const SegmentOptions& options, std::ostream& out, std::ostream& err)
{
    const std::string format = cutListFormat(options);
    const bool toStdout = options.outPath == "-";
    const SegmentationParams params = options.segmentation.params();
    {
        // The motion decoded from the file's text (~0.6 bytes per byte of text; the text has a
        // mapping of its own) from huge pages too; unreadable paths are reported by ClipOptions::load.
        std::error_code ec;
        const auto bytes = std::filesystem::file_size(options.clipPath, ec);
        if (!ec)
            preferHugePages(std::size_t(bytes));
    }
    const auto clip = std::make_shared<const Clip>(options.clip.load(options.clipPath));
    preferHugePages(estimateSegmentationMemory(*clip, params, SimilarityUse::TurnedIntoGraph).totalBytes());
    SegmentationEngine engine(clip, SegmentationEngine::Caching::OneShot);
    TerminalProgress progress("segment", err, TerminalProgress::stderrIsTerminal());
    const SegmentationResult result = engine.run(params, [&progress](double fraction) { return progress.update(fraction); });
    progress.finish();
    if (result.status == SegmentationStatus::Cancelled)
        throw std::runtime_error("segmentation was cancelled");

    if (!options.graphPath.empty())
        writeGraph(options.graphPath, *engine.graph(result.params), options.force);

    const Motion& motion = clip->motion;
    const auto segments = toCutSegments(result, motion.firstFrame, motion.frameNumber(motion.frameCount() - 1));
    auto write = [&](const std::filesystem::path& path, bool overwrite) {
        WriteOptions writeOptions;
        writeOptions.overwrite = overwrite;
        if (format == "csv")
            writeCutsCsv(path, segments, writeOptions);
        else
            writeCutsJson(path, segments, describeResult(result, clip->motionPath, motion.fps), writeOptions);
    };
    if (toStdout) {
        // Through the same writer into a private file, so stdout holds exactly the file's bytes.
        const TemporaryFolder folder;
        const std::filesystem::path path = folder.path() / ("cuts." + format);
        write(path, false);
        std::ifstream in(path, std::ios::binary);
        out << in.rdbuf() << std::flush;
    } else {
        write(options.outPath, options.force);
    }

    (toStdout ? err : out) << segments.size() << " segments (" << methodName(result.params.method) << ", sigma "
                           << result.params.sigmaFrames << " frames = " << result.params.sigmaSeconds() << " s at "
                           << result.params.workingFps << " fps, K " << result.params.k << ", Ncut " << result.ncutValue
                           << ", " << result.seconds * 1000.0 << " ms) -> " << (toStdout ? "stdout" : options.outPath) << '\n';
    for (const std::string& warning : result.warnings)
        err << "warning: " << warning << '\n';
    return ExitOk;
}

CommandAction addSegmentCommand(CLI::App& app)
{
    auto options = std::make_shared<SegmentOptions>();
    CLI::App* command = app.add_subcommand("segment", "Segment a clip into behaviours and write the cut list");
    command->add_option("clip", options->clipPath, "The clip (.amc or .bvh; - reads it from standard input)")->required();
    command->add_option("-o,--out", options->outPath, "Cut list to write: FILE.csv, FILE.json, or - for standard output")
        ->required();
    command->add_option("--format", options->format, "Cut-list format when the file name does not tell (default for -: csv)")
        ->check(CLI::IsMember({"csv", "json"}));
    options->segmentation.addAll(*command);
    options->clip.addTo(*command);
    command->add_option("--export-graph", options->graphPath,
                        "Also write the similarity graph W: int32 N, int32 bandwidth, then the upper band row by row "
                        "as float32");
    command->add_flag("--force", options->force, "Overwrite existing files");
    return [options](std::ostream& out, std::ostream& err) { return runSegment(*options, out, err); };
}

} // namespace motioncuts::cli
