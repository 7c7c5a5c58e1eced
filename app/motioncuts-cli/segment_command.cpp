// SPDX-License-Identifier: MIT
#include "arguments.h"
#include "clip_options.h"
#include "command.h"

#include "core/engine/memory_estimate.h"
#include "core/engine/result_export.h"
#include "core/engine/segmentation_engine.h"
#include "core/io/atomic_file_writer.h"
#include "core/io/cuts_writer.h"

#include <cstdint>
#include <cstdlib>

#if defined(__linux__) && defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#endif

#include <filesystem>
#include <iostream>
#include <limits>
#include <memory>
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

} // namespace

int runSegment(const std::vector<std::string>& args, std::ostream& out)
{
    const Arguments a(args, {"sigma", "sigma-seconds", "k", "method", "features", "fps", "working-fps", "asf", "out", "min-segment", "window", "export-graph"},
                      {"auto", "auto-sigma", "auto-k", "no-refine", "force"});
    if (a.positionals().size() != 1)
        throw UsageError{"segment takes exactly one CLIP.amc"};
    const std::string outPath = a.required("out");
    const std::string extension = std::filesystem::path(outPath).extension().string();
    if (extension != ".csv" && extension != ".json")
        throw UsageError{"--out must end in .csv or .json, got '" + outPath + "'"};

    const SegmentationParams params = segmentationParamsFrom(a);
    {
        // The file's text and the motion decoded from it (~0.6 bytes per byte of text) from
        // huge pages too; unreadable paths are reported by loadClipFrom.
        std::error_code ec;
        const auto bytes = std::filesystem::file_size(a.positionals()[0], ec);
        if (!ec)
            preferHugePages(std::size_t(bytes) * 2);
    }
    const auto clip = std::make_shared<const Clip>(loadClipFrom(a, a.positionals()[0]));
    preferHugePages(estimateSegmentationMemory(*clip, params).totalBytes());
    SegmentationEngine engine(clip, SegmentationEngine::Caching::OneShot);
    const SegmentationResult result = engine.run(params);
    if (result.status == SegmentationStatus::Cancelled)
        throw std::runtime_error("segmentation was cancelled");

    if (const auto graphPath = a.value("export-graph"))
        writeGraph(*graphPath, *engine.graph(result.params), a.has("force"));

    const Motion& motion = clip->motion;
    const auto segments = toCutSegments(result, motion.firstFrame, motion.frameNumber(motion.frameCount() - 1));
    WriteOptions options;
    options.overwrite = a.has("force");
    if (extension == ".csv")
        writeCutsCsv(outPath, segments, options);
    else
        writeCutsJson(outPath, segments, describeResult(result, clip->motionPath, motion.fps), options);

    out << segments.size() << " segments (" << methodName(result.params.method) << ", sigma "
        << result.params.sigmaFrames << " frames = " << result.params.sigmaSeconds() << " s at "
        << result.params.workingFps << " fps, K " << result.params.k << ", Ncut " << result.ncutValue << ", "
        << result.seconds * 1000.0 << " ms) -> " << outPath << '\n';
    for (const std::string& warning : result.warnings)
        std::cerr << "warning: " << warning << '\n';
    return ExitOk;
}

} // namespace motioncuts::cli
