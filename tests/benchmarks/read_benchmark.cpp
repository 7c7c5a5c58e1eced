// SPDX-License-Identifier: MIT
// Read speed of the Acclaim readers on the real CMU subject-86 clips, in MB/s of AMC text, and
// of the BVH reader on a Bandai clip and on 86_01 exported as BVH (the same motion as the AMC).
// Parse: text already in memory (the parser alone). ReadFile: file to Motion (I/O included,
// warm page cache).

#include "core/io/amc_reader.h"
#include "core/io/asf_reader.h"
#include "core/io/bvh_reader.h"
#include "core/io/bvh_writer.h"
#include "core/io/clip_loader.h"
#include "core/io/text_file.h"

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>

using namespace motioncuts;

namespace {

std::string sharedPath(const std::string& relative)
{
    return (std::filesystem::path(MOTIONCUTS_SHARED_DATA_DIR) / relative).string();
}

bool haveData(benchmark::State& state, const std::string& path)
{
    if (std::filesystem::exists(path))
        return true;
    state.SkipWithError(("shared CMU data not found at " + path
                         + "; configure with -DMOTIONCUTS_SHARED_DATA=/path/to/shared/data")
                            .c_str());
    return false;
}

void parseAmc(benchmark::State& state, const std::string& name)
{
    const std::string asf = sharedPath("cmu/86/86.asf");
    const std::string amc = sharedPath("cmu/86/" + name);
    if (!haveData(state, amc))
        return;
    const Skeleton skeleton = AsfReader::readFile(asf);
    const TextFile text = TextFile::read(amc);
    for (auto _ : state) {
        Motion motion = AmcReader::parse(text, skeleton, amc);
        benchmark::DoNotOptimize(motion.values.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(text.text().size()));
}

void readAmcFile(benchmark::State& state, const std::string& name)
{
    const std::string asf = sharedPath("cmu/86/86.asf");
    const std::string amc = sharedPath("cmu/86/" + name);
    if (!haveData(state, amc))
        return;
    const Skeleton skeleton = AsfReader::readFile(asf);
    const auto bytes = int64_t(std::filesystem::file_size(amc));
    for (auto _ : state) {
        Motion motion = AmcReader::readFile(amc, skeleton);
        benchmark::DoNotOptimize(motion.values.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * bytes);
}

void readAsfFile(benchmark::State& state)
{
    const std::string asf = sharedPath("cmu/86/86.asf");
    if (!haveData(state, asf))
        return;
    const auto bytes = int64_t(std::filesystem::file_size(asf));
    for (auto _ : state) {
        Skeleton skeleton = AsfReader::readFile(asf);
        benchmark::DoNotOptimize(skeleton.joints.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * bytes);
}

void parseBvhText(
    benchmark::State& state, std::string_view text, const std::string& path, const BvhReadOptions& options)
{
    for (auto _ : state) {
        Clip clip = BvhReader::parse(text, path, options);
        benchmark::DoNotOptimize(clip.motion.values.data());
    }
    state.SetBytesProcessed(int64_t(state.iterations()) * int64_t(text.size()));
}

// A real BVH file (the unit, up axis and root guessed, as a user's file is read).
void parseBvh(benchmark::State& state, const std::string& relative)
{
    const std::string path = sharedPath(relative);
    if (!haveData(state, path))
        return;
    parseBvhText(state, TextFile::read(path), path, {});
}

// 86_01 as `motioncuts-cli export --format bvh` writes it (BvhWriter, metres, all 4,579 frames,
// shortest round-trip numbers); `givenUnits`: --units/--up set, so nothing is guessed.
void parseBvhExportOf86_01(benchmark::State& state, bool givenUnits)
{
    const std::string asf = sharedPath("cmu/86/86.asf");
    const std::string amc = sharedPath("cmu/86/86_01.amc");
    if (!haveData(state, amc))
        return;
    const Clip clip = loadClip(amc, asf);
    const std::string text = BvhWriter::format(clip, 0, clip.motion.frameCount() - 1);
    BvhReadOptions options;
    if (givenUnits) {
        options.metresPerUnit = 1.0;
        options.up = UpAxis::Y;
    }
    parseBvhText(state, text, "86_01.bvh", options);
}

} // namespace

BENCHMARK_CAPTURE(parseBvh, bandai_walk_elderly, std::string("bandai/dataset-2/dataset-2_walk_elderly_001.bvh"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(parseBvhExportOf86_01, guessed, false)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(parseBvhExportOf86_01, given_units, true)->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(parseAmc, 86_01, std::string("86_01.amc"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(parseAmc, 86_09, std::string("86_09.amc"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readAmcFile, 86_01, std::string("86_01.amc"))->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(readAmcFile, 86_09, std::string("86_09.amc"))->Unit(benchmark::kMillisecond);
BENCHMARK(readAsfFile)->Unit(benchmark::kMicrosecond);

BENCHMARK_MAIN();
